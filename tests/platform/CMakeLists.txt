# The tests of platform/, one folder per folder of platform/ (tests/CMakeLists.txt).
depthcap_add_module_folders()
