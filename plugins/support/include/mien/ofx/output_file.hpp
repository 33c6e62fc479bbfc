// Before a node's button writes the file a parameter names: what `mien`'s output check is
// for the command line, with the parameters named. Refused, with a persistent message naming
// both parameters, are an output that is the same file as one of the node's inputs (by device
// and inode, however the path is spelt: Fit Face's fit file set to its landmark file would
// replace the track), and an existing file that is not of the kind the node writes (its JSON
// "schema" is another, or it is no JSON: a plate frame chosen by mistake), which is never
// replaced. A missing or empty output, or one of the right kind, passes.
#pragma once

#include <string>
#include <vector>

namespace mien::ofx {

struct FileParam {
  const char* param;  // the parameter's name, as hosts and graphs know it
  std::string path;
};

// `schema`: the kind written, e.g. "mien.fit" (docs/formats.md). Throws mien::Error.
void check_output_param(const std::vector<FileParam>& inputs, const FileParam& output,
                        const std::string& schema);

}  // namespace mien::ofx
