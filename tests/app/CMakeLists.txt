# The tests of app/, one folder per executable of app/ (tests/CMakeLists.txt).
depthcap_add_module_folders()
