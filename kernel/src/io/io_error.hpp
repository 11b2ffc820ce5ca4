#pragma once
/// @file io_error.hpp
/// Failures of the output side, kept apart from input errors (vfsim::Error, exit status 1):
/// a write that failed (disk full, file too large, permissions) or an output folder that
/// cannot be used is OutputError (exit status 6); an output folder another run is writing
/// into at the same moment is OutputBusy (exit status 7).
#include <vfsim/error.hpp>

namespace vfsim {

/// An output could not be written, or the output folder cannot be used (not a folder, not
/// a vfsim run folder). The message names the path, the system's reason and the fix.
class OutputError : public Error {
public:
    using Error::Error;
};

/// The output folder is locked by another run that is writing into it now.
class OutputBusy : public OutputError {
public:
    using OutputError::OutputError;
};

}  // namespace vfsim
