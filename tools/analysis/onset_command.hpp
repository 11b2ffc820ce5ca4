#pragma once
// `vfsim onset DECK [--p-min P] [--p-max P] [--p-step P] [-o DIR] [--set key=value]... [--quiet]`:
// the phonation onset pressure and frequency from the linear stability of the flow-loaded
// equilibrium (analysis/onset_scan.hpp). The deck's [flow] p_sub is replaced by the scan's
// values (--set flow.p_sub=…). Same validation, folder handling and exit statuses as
// `vfsim run` (3: a point of the scan failed, e.g. in contact).
namespace vfsim::analysis {

int onset_command(int argc, char** argv);

}  // namespace vfsim::analysis
