// DaemonConfig -> TOML through the key tables of config_keys.h.
#include "lib/config/config_keys.h"
#include "lib/config/daemon_config.h"

namespace depthcap {

std::string DaemonConfigToToml(const DaemonConfig& config) {
  std::string text;
  for (const config_internal::SectionSpec& section : config_internal::DaemonSections()) {
    text += "[" + std::string(section.name) + "]\n";
    for (const auto& key : section.keys) text += std::string(key.name) + " = " + key.format(config) + "\n";
    text += "\n";
  }
  for (const TargetConfig& target : config.targets) {
    text += "[[target]]\n";
    for (const auto& key : config_internal::TargetKeys()) {
      text += std::string(key.name) + " = " + key.format(target) + "\n";
    }
    text += "\n";
  }
  return text;
}

}  // namespace depthcap
