# depthcapd: the appliance daemon. Everything but main.cc is a library so the tests
# (tests/app/depthcapd) can drive the capture thread, the mailbox and the service directly.
add_library(depthcapd_core STATIC
  mailbox.cc capture.cc openni_source.cc latency.cc model_loader.cc options.cc pipeline_settings.cc
  send_errors.cc service.cc wiring.cc)
depthcap_target_defaults(depthcapd_core)
target_link_libraries(depthcapd_core PUBLIC depthcap_pipeline depthcap_openni depthcap_fs depthcap_store
  depthcap_usb depthcap_config depthcap_osc depthcap_net depthcap_systemd depthcap_virtualcam Threads::Threads)
target_compile_definitions(depthcapd_core PRIVATE DEPTHCAP_VERSION="${PROJECT_VERSION}")

add_executable(depthcapd main.cc)
depthcap_target_defaults(depthcapd)
target_link_libraries(depthcapd PRIVATE depthcapd_core)
target_compile_definitions(depthcapd PRIVATE DEPTHCAP_VERSION="${PROJECT_VERSION}")
# As for the CLI: the build tree's private OpenNI2 folder (our virtual camera and the
# .oni player) by run path; installed, the system's OpenNI2 and drivers.
if(DEPTHCAP_OPENNI2_DIR)
  set_target_properties(depthcapd PROPERTIES BUILD_RPATH ${DEPTHCAP_OPENNI2_DIR})
  add_dependencies(depthcapd depthcap_openni2_dir)
endif()
install(TARGETS depthcapd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT depthcap)
