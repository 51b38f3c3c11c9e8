# The libFuzzer target is built with clang (libFuzzer and ASan come with clang 14 and
# libclang-rt-14-dev) even when the project's compiler is g++: it compiles the
# Qt-free sources a peer's bytes reach directly, so nothing else is built twice with
# different compilers. scripts/test runs it for a bounded time from corpus/.
find_program(PIEZO_CLANGXX NAMES clang++-14 clang++)
if(NOT PIEZO_CLANGXX)
    message(STATUS "clang++ not found: the fuzz target is not built")
    return()
endif()
set(core ${PROJECT_SOURCE_DIR}/core)
set(fuzz_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_scpi.cpp
    ${core}/protocol/scpi_error.cpp ${core}/protocol/scpi_parser.cpp
    ${core}/protocol/line_assembler.cpp ${core}/protocol/response_assembler.cpp
    ${core}/firmware/firmware.cpp ${core}/firmware/recorder.cpp ${core}/firmware/sequence.cpp
    ${core}/firmware/command_engine.cpp ${core}/firmware/command_table.cpp
    ${core}/firmware/hysteresis_commands.cpp ${core}/firmware/motion_commands.cpp
    ${core}/firmware/state_commands.cpp ${core}/firmware/state_file.cpp
    ${core}/firmware/coarse_commands.cpp
    ${core}/firmware/servo_state.cpp
    ${core}/plant/piezo_plant.cpp ${core}/plant/stick_slip.cpp
    ${core}/ident/transfer_function.cpp ${core}/math/polynomial.cpp
    ${core}/control/pid.cpp ${core}/control/prandtl_ishlinskii.cpp
    ${core}/control/reference_shaper.cpp ${core}/control/motion_profile.cpp)
add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_scpi
    COMMAND ${PIEZO_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -DPIEZODESK_VERSION="${PROJECT_VERSION}"
            -I${core} "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
            ${fuzz_sources} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_scpi
    DEPENDS ${fuzz_sources}
    COMMAND_EXPAND_LISTS
    COMMENT "Building the libFuzzer target fuzz_scpi with clang"
    VERBATIM)
add_custom_target(fuzzers ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/fuzz_scpi)
