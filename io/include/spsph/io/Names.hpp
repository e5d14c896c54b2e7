#pragma once
// Names of the case-file enumerations, as written in case files and output metadata.

#include <spsph/io/CaseConfig.hpp>

namespace spsph::io {

const char* to_string(Method m);
const char* to_string(MaterialModel m);
const char* to_string(DensityMode m);
const char* to_string(StressPointApproach a);
const char* to_string(StressPointTransfer t);
const char* to_string(StressPointCspm c);
const char* to_string(StressPointMotionRule m);

}  // namespace spsph::io
