// Runs one batch object in a child process (fork), so that an object that
// crashes the process (a third-party reader aborting on a malformed file,
// say) is recorded as failed and the batch goes on; memory is returned to
// the system after every object as a bonus. The child runs run_object_job()
// and sends its outcome back through a pipe; a child that dies by a signal
// or without an answer becomes a Failed outcome with <name>.error.txt.
//
// The parent never touches HDF5, TBB, Embree or assimp (the child does it
// all, the skip check included), so forking from the parent's job threads
// cannot inherit a lock held by one of those libraries.
#pragma once

#include "batch_job.hpp"

namespace inertigrasp::apps {

[[nodiscard]] ObjectOutcome run_object_job_isolated(const ManifestEntry& entry, const BatchPlanSettings& settings,
                                                    const std::filesystem::path& out_dir);

}  // namespace inertigrasp::apps
