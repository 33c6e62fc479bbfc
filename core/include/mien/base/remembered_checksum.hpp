// The CRC-32 of a file that a long-lived process checks again and again (a plug-in checks
// a sidecar's references on every render call, and a host may call once per tile): computed
// again only when the file may have changed since this process last read it.
#pragma once

#include <cstdint>
#include <string>

namespace mien {

// crc32_of_file(path), remembered per path with the file's device, inode, size and
// modification and change times. A file whose times lie within two seconds of when it was
// read is never remembered: a timestamp's granularity (a kernel tick) could hide a rewrite of
// the same size in the same tick, as git's "racy" index entries can. Thread safe; throws as
// crc32_of_file does.
uint32_t remembered_crc32_of_file(const std::string& path);

}  // namespace mien
