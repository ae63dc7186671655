# Everything OS or device: terminal, files written atomically, and (later) OpenNI2,
# the virtual-camera driver, UDP, signals and systemd. May include lib/, never app/.
depthcap_add_module_folders()
