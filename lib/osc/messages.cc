#include "lib/osc/messages.h"

#include <string>

namespace depthcap::osc {

Result<Profile> ParseProfile(std::string_view name) {
  if (name == "depthcap") return Profile::kDepthcap;
  if (name == "osceleton") return Profile::kOsceleton;
  if (name == "touchdesigner") return Profile::kTouchDesigner;
  return Status::InvalidArgument("unknown OSC profile '" + std::string(name) +
                                 "' (choose depthcap, osceleton or touchdesigner)");
}

Result<Units> ParseUnits(std::string_view name) {
  if (name == "mm") return Units::kMillimetres;
  if (name == "m") return Units::kMetres;
  if (name == "normalised" || name == "normalized") return Units::kOsceletonNormalised;
  return Status::InvalidArgument("unknown OSC units '" + std::string(name) + "' (choose mm, m or normalised)");
}

const char* ProfileName(Profile p) {
  switch (p) {
    case Profile::kDepthcap: return "depthcap";
    case Profile::kOsceleton: return "osceleton";
    case Profile::kTouchDesigner: return "touchdesigner";
  }
  return "?";
}

const char* UnitsName(Units u) {
  switch (u) {
    case Units::kMillimetres: return "mm";
    case Units::kMetres: return "m";
    case Units::kOsceletonNormalised: return "normalised";
  }
  return "?";
}

}  // namespace depthcap::osc
