#include "lib/config/daemon_config.h"
#include "lib/config/example_config.h"

namespace depthcap {

std::string ExampleConfigText() { return config_internal::kExampleConfig; }

}  // namespace depthcap
