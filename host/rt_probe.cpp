#include "host/rt_probe.h"

#include <dlfcn.h>

namespace msd::host {

const MsdRtProbe* FindRtProbe() {
  return static_cast<const MsdRtProbe*>(dlsym(RTLD_DEFAULT, "msd_rt_probe"));
}

}  // namespace msd::host
