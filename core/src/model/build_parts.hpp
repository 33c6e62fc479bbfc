// The parts both bilinear routes of mien/model/builder.hpp share (internal to core): the shapes per
// identity, the mesh topology and names, the checks of the finished model (deformation transfer
// onto ICT's own neutral, expressions on the mean identity, held-out identities) and the
// metadata written into the file.
#pragma once

#include <string>

#include "mien/model/builder.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/ict_facekit.hpp"

namespace mien::model_build {

constexpr int kShapesPerIdentity = 54;  // the neutral and ICT's 53 expressions

void fill_topology(FaceModelData& data, const IctFaceKit& kit);

// Fills transfer_self_error_mm, expression_delta_* and held_out_rms_mm of `out`.
void measure_finished_model(const IctFaceKit& kit, const FaceModel& model,
                            const ModelBuildOptions& options, ModelBuildReport& out);

// The metadata JSON of a bilinear model: options and every figure of the report.
std::string bilinear_metadata(const IctFaceKit& kit, const ModelBuildOptions& options,
                              const ModelBuildReport& report);

// The bilinear model in ICT's identity coordinates (IdentitySpace::ict_modes;
// model/ict_identity_model.cpp).
FaceModel build_ict_identity_model(const IctFaceKit& kit, const ModelBuildOptions& options,
                                   ModelBuildReport* report);

}  // namespace mien::model_build
