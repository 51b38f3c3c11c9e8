qt_add_executable(piezoctl
    main.cpp
    command.h
    cli_device.h cli_device.cpp
    cli_options.h cli_options.cpp
    cli_range.h cli_range.cpp
    # sub-commands: one file each
    cmd_identify.cpp
    cmd_fit_static.cpp
    cmd_simulate_pid.cpp
    cmd_tune.cpp
    cmd_compensate.cpp
    cmd_scpi.cpp
    cmd_runs.cpp
    cmd_export.cpp
    cmd_import.cpp
    cmd_run.cpp
    cmd_move.cpp
    cmd_config.cpp
    cmd_coarse.cpp
)
target_link_libraries(piezoctl PRIVATE piezocore piezo_warnings)
set_target_properties(piezoctl PROPERTIES MACOSX_BUNDLE OFF)
