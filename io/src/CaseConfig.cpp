#include <spsph/io/CaseConfig.hpp>
#include <spsph/io/Names.hpp>

namespace spsph::io {

const char* to_string(Method m) { return name_of(kMethodNames, m); }
const char* to_string(MaterialModel m) { return name_of(kMaterialModelNames, m); }
const char* to_string(DensityMode m) { return name_of(kDensityModeNames, m); }
const char* to_string(Placement p) { return name_of(kPlacementNames, p); }
const char* to_string(StressPointApproach a) { return name_of(kStressPointApproachNames, a); }
const char* to_string(StressPointTransfer t) { return name_of(kStressPointTransferNames, t); }
const char* to_string(StressPointCspm c) { return name_of(kStressPointCspmNames, c); }
const char* to_string(StressPointMotionRule m) { return name_of(kStressPointMotionNames, m); }
const char* to_string(DragLawChoice d) { return name_of(kDragLawNames, d); }

}  // namespace spsph::io
