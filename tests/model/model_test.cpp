// The face models built from ICT-FaceKit: the additive embedding against ICT's own linear
// model read straight from the OBJ files, deformation transfer, the HOSVD model on held-out
// identities, row-restricted evaluation, and refusal of damaged model files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>

#include "mien/base/error.hpp"
#include "mien/model/builder.hpp"
#include "mien/model/face_model.hpp"
#include "mien/model/ict_facekit.hpp"
#include "mien/model/model_file.hpp"
#include "mien/model/obj.hpp"
#include "test_support.hpp"

namespace mien {
namespace {

namespace fs = std::filesystem;

const IctFaceKit& facekit() {
  static const IctFaceKit kit = read_ict_facekit(test::facekit_dir().string(), FaceRegion::full);
  return kit;
}
const FaceModel& default_model() {
  static const FaceModel model = read_face_model(test::model_path("default").string());
  return model;
}
const FaceModel& additive_model() {
  static const FaceModel model = read_face_model(test::model_path("additive").string());
  return model;
}

double rms_mm(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return 10.0 * std::sqrt((a - b).colwise().squaredNorm().mean());
}

using test::file_bytes;

TEST(ModelTest, AdditiveEmbeddingEqualsIctLinearModelFromTheObjFiles) {
  // ICT's model evaluated independently of the loader: neutral + Σ w·ID + Σ b·EX, each
  // mode the difference of two OBJ files read here.
  const std::string dir = test::facekit_dir().string();
  const ObjMesh neutral = read_obj(dir + "/generic_neutral_mesh.obj");
  const int n = region_vertex_count(FaceRegion::full);
  std::mt19937 random(7);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);

  const FaceModel& model = additive_model();
  ASSERT_EQ(model.layout(), ModelLayout::additive);
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(model.identity_modes());
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(model.expression_modes());
  gamma(0) = beta(0) = 1;
  Eigen::Matrix3Xd expected = neutral.vertices.leftCols(n).cast<double>();
  for (int j = 0; j < 50; ++j) {
    char name[32];
    std::snprintf(name, sizeof name, "/identity%03d.obj", j);
    const ObjMesh mode = read_obj(dir + name);
    gamma(1 + j) = normal(random);
    expected += gamma(1 + j) * (mode.vertices.leftCols(n).cast<double>() -
                                neutral.vertices.leftCols(n).cast<double>());
  }
  for (const std::string name :
       {"mouthSmile_L", "mouthSmile_R", "jawOpen", "eyeBlink_L", "browInnerUp_R"}) {
    const ObjMesh target = read_obj(dir + "/" + name + ".obj");
    const double weight = unit(random);
    const auto& names = model.expression_names();
    const int k = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
    ASSERT_LT(k, static_cast<int>(names.size())) << name;
    beta(1 + k) = weight;
    expected += weight * (target.vertices.leftCols(n).cast<double>() -
                          neutral.vertices.leftCols(n).cast<double>());
  }
  const Eigen::Matrix3Xd shape = model.shape(beta, gamma);
  const double worst = (shape - expected).cwiseAbs().maxCoeff();
  EXPECT_LT(worst, 1e-5) << "cm";
  RecordProperty("additive_max_error_cm", std::to_string(worst));
}

TEST(ModelTest, DeformationTransferOntoIctNeutralReproducesIctDeltas) {
  const IctFaceKit& kit = facekit();
  const auto shapes = transfer_expressions(kit, Eigen::VectorXd::Zero(kit.identity_modes.size()));
  ASSERT_EQ(shapes.size(), 54u);
  double worst_mm = 0;
  for (size_t k = 0; k < kit.expression_deltas.size(); ++k)
    worst_mm = std::max(
        worst_mm,
        10 * (shapes[k + 1] - kit.neutral - kit.expression_deltas[k]).colwise().norm().maxCoeff());
  EXPECT_LT(worst_mm, 1e-6);  // measured 1.5e-11 mm: the transfer is exact up to rounding
}

TEST(ModelTest, DeformationTransferAdaptsExpressionsToAnotherIdentity) {
  // On a different identity the transferred smile is not ICT's delta pasted on (that is
  // what the transfer is for), yet stays close to it: same expression, another face.
  const IctFaceKit& kit = facekit();
  const Eigen::MatrixXd weights =
      sample_identity_weights(2, static_cast<int>(kit.identity_modes.size()), 99);
  const auto shapes = transfer_expressions(kit, weights.row(1).transpose());
  const auto& names = kit.expression_names;
  const size_t smile = std::find(names.begin(), names.end(), "mouthSmile_L") - names.begin();
  const Eigen::Matrix3Xd transferred_delta = shapes[smile + 1] - shapes[0];
  const double difference = rms_mm(transferred_delta, kit.expression_deltas[smile]);
  const double magnitude =
      10 * std::sqrt(kit.expression_deltas[smile].colwise().squaredNorm().mean());
  EXPECT_GT(difference, 0.01 * magnitude);
  EXPECT_LT(difference, 0.5 * magnitude);
}

TEST(ModelTest, BilinearModelReconstructsHeldOutIdentitiesWithinTheReportedError) {
  const FaceModel& model = default_model();
  ASSERT_EQ(model.layout(), ModelLayout::bilinear);
  const auto meta = nlohmann::json::parse(model.metadata_json());
  const double reported = meta.at("held_out_rms_mm").get<double>();
  // Issue 16's goal for the default model: ICT identities within 0.8 mm (measured 0.75; the
  // sampled model of 13 identity modes: 2.08).
  EXPECT_LE(reported, 0.8);
  const IctFaceKit& kit = facekit();
  // Identities neither the training set nor the builder's own held-out draws contain.
  const Eigen::MatrixXd weights =
      sample_identity_weights(3, static_cast<int>(kit.identity_modes.size()), 4242);
  for (int h = 1; h < 3; ++h) {
    const double rms =
        reconstruction_rms_mm(model, transfer_expressions(kit, weights.row(h).transpose()));
    // The reported figure is the RMS over 8 draws; single identities spread about ±30% around it.
    EXPECT_LT(rms, 1.4 * reported) << "held-out identity " << h;
    EXPECT_LT(rms, 3.0) << "mm, held-out identity " << h;
  }
}

TEST(ModelTest, DefaultModelsNeutralIsIctsOwnLinearIdentitySpace) {
  // The default model's γ = [1, w] are ICT's own weights on its first I − 1 identity modes
  // (IdentitySpace::ict_modes): its neutral at any w is ICT's neutral + Σ w·ID, up to the
  // float32 core and the 40 of 54 expression modes (training RMS 0.10 mm, most of it in the
  // expressions), for identities it was not built from.
  const FaceModel& model = default_model();
  const IctFaceKit& kit = facekit();
  const auto meta = nlohmann::json::parse(model.metadata_json());
  ASSERT_EQ(meta.at("options").at("identity_space"), "ict_modes");
  const int modes = model.identity_modes() - 1;
  const Eigen::MatrixXd weights = sample_identity_weights(3, modes, 777);
  for (int h = 1; h < 3; ++h) {
    Eigen::VectorXd gamma(model.identity_modes());
    gamma << 1.0, weights.row(h).transpose();
    Eigen::Matrix3Xd ict = kit.neutral;
    for (int j = 0; j < modes; ++j) ict += weights(h, j) * kit.identity_modes[j];
    EXPECT_LT(rms_mm(model.shape(model.neutral_expression(), gamma), ict), 0.05)
        << "identity " << h;
  }
}

TEST(ModelTest, BilinearModelReproducesTheMeanIdentitysExpressions) {
  // Training identity 0 is ICT's generic neutral; its expressions must come back closely.
  const FaceModel& model = default_model();
  const IctFaceKit& kit = facekit();
  const Eigen::VectorXd gamma = model.training_identity(0);
  EXPECT_LT(rms_mm(model.shape(model.neutral_expression(), gamma), kit.neutral), 1.5);
  for (const std::string name : {"mouthSmile_L", "jawOpen", "eyeBlink_R"}) {
    const auto& names = kit.expression_names;
    const size_t k = std::find(names.begin(), names.end(), name) - names.begin();
    const Eigen::Matrix3Xd shape = model.shape(model.named_expression(name), gamma);
    EXPECT_LT(rms_mm(shape, kit.neutral + kit.expression_deltas[k]), 1.5) << name;
    // And the expression itself (shape minus neutral) keeps most of its motion.
    const Eigen::Matrix3Xd delta = shape - model.shape(model.neutral_expression(), gamma);
    const double magnitude =
        10 * std::sqrt(kit.expression_deltas[k].colwise().squaredNorm().mean());
    EXPECT_LT(rms_mm(delta, kit.expression_deltas[k]), 0.25 * magnitude) << name;
  }
}

TEST(ModelTest, RowRestrictedEvaluationEqualsRowsOfTheFullShape) {
  std::mt19937 random(3);
  std::normal_distribution<double> normal(0, 1);
  for (const FaceModel* model : {&default_model(), &additive_model()}) {
    Eigen::VectorXd beta(model->expression_modes()), gamma(model->identity_modes());
    for (auto* v : {&beta, &gamma})
      for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = normal(random);
    const Eigen::Matrix3Xd full = model->shape(beta, gamma);
    std::vector<int> rows = model->landmarks_ibug68();
    rows.insert(rows.end(), model->contour_left().begin(), model->contour_left().end());
    const Eigen::Matrix3Xd some = model->vertices(beta, gamma, rows);
    // The same sums in the same order; with FMA, a row's place in Eigen's vector blocks
    // decides whether a product is rounded before its addition, so equal to a few ulps.
    for (size_t k = 0; k < rows.size(); ++k)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(some(c, k), full(c, rows[k]), 1e-14 * std::max(1.0, std::abs(full(c, rows[k]))))
            << "vertex " << rows[k];
    // The identity-side contraction gives the same shape (another summation order).
    const Eigen::VectorXd by_identity =
        model->mean_rows(rows) + model->identity_basis(beta, rows) * gamma;
    const Eigen::Map<const Eigen::VectorXd> by_expression(some.data(), some.size());
    EXPECT_LT((by_identity - by_expression).cwiseAbs().maxCoeff(), 1e-9);
    // The identity rows as a linear map of β at one vertex.
    const Eigen::MatrixXd at_vertex = model->identity_basis(beta, {rows[5]});
    const Eigen::VectorXd mapped = model->identity_map(rows[5]) * beta;
    const auto I = model->identity_modes();
    for (int c = 0; c < 3; ++c)
      EXPECT_LT((mapped.segment(c * I, I) - at_vertex.row(c).transpose()).norm(),
                1e-12 * at_vertex.norm());
  }
}

TEST(ModelTest, LandmarkMapsFollowTheStatedConventions) {
  const FaceModel& model = default_model();
  const auto& ibug = model.landmarks_ibug68();
  ASSERT_EQ(ibug.size(), 68u);
  EXPECT_EQ(ibug[30], 4857);  // nose tip (1-based iBUG 31), from the ICT README list
  EXPECT_EQ(ibug[8], 966);    // chin
  EXPECT_EQ(ibug[0],
            1278);  // jaw points: ICT's jawline vertices for fitting, not its markup vertices
  EXPECT_EQ(ibug[16], 3496);
  const auto points66 = model.landmarks_66();
  ASSERT_EQ(points66.size(), 66u);
  EXPECT_EQ(points66[59], ibug[59]);
  EXPECT_EQ(points66[60], ibug[61]);  // inner mouth corner 60 (1-based 61) left out
  EXPECT_EQ(points66[63], ibug[65]);  // and 64 (1-based 65)
  // The jawline landmarks 6 and 7 lie on the right contour chain, 9 and 10 on the left.
  const auto on = [](const std::vector<int>& chain, int v) {
    return std::count(chain.begin(), chain.end(), v) == 1;
  };
  EXPECT_TRUE(on(model.contour_right(), ibug[6]) && on(model.contour_right(), ibug[7]));
  EXPECT_TRUE(on(model.contour_left(), ibug[9]) && on(model.contour_left(), ibug[10]));
}

TEST(ModelTest, ModelFileRoundTripsBitForBit) {
  test::TempDir dir;
  const FaceModel& model = additive_model();
  write_face_model((dir / "copy.mienmodel").string(), model);
  EXPECT_EQ(file_bytes(dir / "copy.mienmodel"), file_bytes(test::model_path("additive")));
  const FaceModel copy = read_face_model((dir / "copy.mienmodel").string());
  EXPECT_EQ(copy.checksum(), model.checksum());
  EXPECT_EQ(copy.expression_names(), model.expression_names());
  EXPECT_EQ(copy.core_values(), model.core_values());
}

// Writes a damaged copy of the additive model file and returns the error message it gets.
std::string refusal_of(const std::function<void(std::string&)>& damage) {
  test::TempDir dir;
  std::string bytes = file_bytes(test::model_path("additive"));
  damage(bytes);
  const fs::path path = dir / "damaged.mienmodel";
  std::ofstream(path, std::ios::binary).write(bytes.data(), bytes.size());
  try {
    read_face_model(path.string());
  } catch (const Error& error) {
    EXPECT_EQ(error.context().file, path.string());
    return error.what();
  }
  return "(accepted)";
}

uint32_t& header_word(std::string& bytes,
                      int index) {  // the header's 32-bit fields after the magic
  return *reinterpret_cast<uint32_t*>(bytes.data() + 8 + 4 * index);
}

TEST(ModelTest, DamagedModelFilesAreRefusedWithTheRightMessage) {
  using ::testing::HasSubstr;
  EXPECT_THAT(refusal_of([](std::string& b) { b[0] = 'X'; }), HasSubstr("not a Mien model file"));
  EXPECT_THAT(refusal_of([](std::string& b) { header_word(b, 0) = 2; }),
              HasSubstr("model file version 2, this build reads version 1"));
  EXPECT_THAT(refusal_of([](std::string& b) { b.resize(b.size() - 1000); }),
              HasSubstr("truncated"));
  EXPECT_THAT(refusal_of([](std::string& b) { b.resize(40); }),
              HasSubstr("shorter than the 72-byte header"));
  EXPECT_THAT(refusal_of([](std::string& b) { header_word(b, 2) += 1; }),
              HasSubstr("sizes do not add up"));
  EXPECT_THAT(refusal_of([](std::string& b) { b[b.size() / 2] ^= 0x40; }),
              HasSubstr("checksum mismatch"));
}

}  // namespace
}  // namespace mien
