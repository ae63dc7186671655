# The tests of lib/, one folder per folder of lib/ (tests/CMakeLists.txt).
depthcap_add_module_folders()
