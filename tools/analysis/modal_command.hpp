#pragma once
// `vfsim modal DECK [-n N] [-o DIR] [--set key=value]... [--quiet]`: the lowest N natural modes of
// the solid linearised about the deck's static (swollen) state. The same deck validation,
// output-folder handling and exit statuses as `vfsim run` (0 ok, 1 input error, 2 usage,
// 3 solver failure: the static solve or the eigensolver).
namespace vfsim::analysis {

int modal_command(int argc, char** argv);

}  // namespace vfsim::analysis
