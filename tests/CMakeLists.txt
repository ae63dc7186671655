# The tests, one folder per folder of the tree they test: tests/lib/<module> for
# lib/<module>, tests/platform/<module> for platform/<module>, tests/app/<executable>
# for app/<executable> (tests/app/depthcap/eval for app/depthcap/eval), tests/tools
# for tools/, tests/systemd for systemd/. A folder holds that code's Catch2 tests and
# its end-to-end tests, also those that start the executables to check it (the
# Kinect driver's, in tests/platform/kinect); an end-to-end test of what an
# executable does as a whole lives beside that executable's tests. Helpers that one
# folder's tests use live there; helpers of several folders (or of bench/, fuzz/) in
# tests/support, which tests nothing. tests/package: scripts tools/package-tests runs
# inside installed systems (not ctest tests).
depthcap_add_module_folders()
