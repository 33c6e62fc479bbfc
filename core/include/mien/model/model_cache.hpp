// One cache of face models for the whole process (within one OpenFX bundle: each bundle links
// its own copy of core). The default model is 231 MB and takes about a second to read; a host
// such as MLT's melt creates a node instance per frame, and `mien edit` runs five stages, so
// reading the file once per instance or per stage multiplied both the time and the memory.
//
// A model is keyed by its file's canonical path and identified by device, inode, size and
// modification time: a file replaced (atomically, a new inode) or rewritten is read again, an
// unchanged one is not. The model last asked for stays loaded after its users let it go (the
// next instance of a per-frame host asks for it again); the others are freed with their last
// user. Thread-safe: concurrent callers of one file wait for one read.
#pragma once

#include <memory>
#include <string>

#include "mien/model/face_model.hpp"

namespace mien {

// The model in the file at `path`, read at most once while the file is unchanged. Throws
// mien::Error naming the file, as read_face_model does.
std::shared_ptr<const FaceModel> shared_face_model(const std::string& path);

// How many times the cache read a file since the process started (for tests and diagnostics).
int shared_face_model_reads();

}  // namespace mien
