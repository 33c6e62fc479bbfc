// The sidecars one sequence render reads stay one snapshot. Between the host's begin and end
// of a sequence render, each file a frame reads is pinned at the bytes the first frame read;
// a later frame that finds other bytes fails naming the file. Without this, a retime sidecar
// replaced while a farm task rendered gave a sequence half of one edit and half of another,
// with exit 0 (`mien blend` reads its sidecars once per run). Outside a sequence render
// (interactive renders) nothing is pinned: an edited file is simply read again.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace mien::ofx {

class SequenceSnapshot {
 public:
  void begin();  // the begin-sequence-render action
  void end();    // the end-sequence-render action
  // During a sequence render: throws mien::Error naming `path` when its bytes differ from
  // those the sequence first read (the size and time are compared first, the CRC-32 only
  // when they changed). Call after reading the file, so that a change before is caught.
  void check(const std::string& path);

 private:
  struct Stamp {
    std::uintmax_t size = 0;
    std::filesystem::file_time_type time{};
    uint32_t checksum = 0;
  };
  std::mutex mutex_;
  int depth_ = 0;  // nested or overlapping sequences (a host may render several at once)
  std::map<std::string, Stamp> pinned_;
};

}  // namespace mien::ofx
