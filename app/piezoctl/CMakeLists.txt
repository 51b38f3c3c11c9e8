qt_add_executable(piezoctl
    main.cpp
    command.h
    cli_device.h cli_device.cpp
    # sub-commands: one file each
    cmd_scpi.cpp
)
target_link_libraries(piezoctl PRIVATE piezocore piezo_warnings)
set_target_properties(piezoctl PROPERTIES MACOSX_BUNDLE OFF)
