# tests for core/control: piezo_add_test(<name> <sources...>)
