#include "mien/model/ict_facekit.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <thread>

#include "base/json_fields.hpp"
#include "mien/base/error.hpp"
#include "mien/base/text_file.hpp"
#include "mien/model/obj.hpp"

namespace mien {
namespace {

// The extended jawline vertex chains of the ICT-FaceKit README ("Right/Left extended
// jawline"); they are not in vertex_indices.json. Each is a superset of the jawline
// vertices that substitute iBUG points 0-7 (right) and 9-16 (left).
const std::vector<int> kExtendedJawRight = {1280, 1278, 1275, 1272, 1248, 12,  820,  1834, 1902,
                                            243,  844,  781,  1673, 2199, 801, 1447, 800};
const std::vector<int> kExtendedJawLeft = {3041, 3661, 3042, 4390, 3880, 3022, 3085, 2484, 4102,
                                           4036, 3061, 2253, 3466, 3490, 3493, 3496, 3498};

// ICT README: "Right jawline (substitutes 0-7 in Multi PIE)" and "Left jawline (substitutes
// 9-16)": the jaw-line vertices a fit should start its contour landmarks from (they lie on
// the extended chains, so the contour re-matching of §3.1.2 moves them along the chain).
const int kJawlineRight[8] = {1278, 1272, 12, 1834, 243, 781, 2199, 1447};
const int kJawlineLeft[8] = {3661, 4390, 3022, 2484, 4036, 2253, 3490, 3496};

std::vector<int> read_index_list(const nlohmann::json& json, const std::string& key,
                                 const std::string& path) {
  if (!json.contains(key) || !json[key].is_array())
    throw Error({path, {}, key}, "missing or not a list");
  std::vector<int> list;
  for (const auto& value : json[key]) {
    if (!value.is_number_integer())
      throw Error({path, {}, key}, "holds a value that is not an integer");
    list.push_back(value.get<int>());
  }
  return list;
}

// Runs job(i) for i in [0, count) on all cores; rethrows the first failure.
template <typename Job>
void parallel_for(int count, Job job) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const unsigned n = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned t = 0; t < n; ++t) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

int region_vertex_count(FaceRegion region) { return region == FaceRegion::full ? 9409 : 6706; }
const char* region_name(FaceRegion region) {
  return region == FaceRegion::full ? "full" : "narrow";
}

IctFaceKit read_ict_facekit(const std::string& folder, FaceRegion region, int identity_count) {
  const std::string indices_path = folder + "/vertex_indices.json";
  if (!std::ifstream(indices_path))
    throw Error({indices_path, {}, {}}, "cannot open (is this an ICT-FaceKit FaceXModel folder?)");
  const nlohmann::json indices =
      json_fields::parse_text(read_text_file(indices_path), indices_path);
  if (identity_count < 0 || identity_count > 100)
    throw Error({folder, {}, "identity_count"}, "must be between 0 and 100");

  const int n = region_vertex_count(region);
  IctFaceKit kit;
  kit.landmarks_ibug68 = read_index_list(indices, "idx_to_landmark_verts", indices_path);
  if (kit.landmarks_ibug68.size() != 68)
    throw Error({indices_path, {}, "idx_to_landmark_verts"}, "expected 68 landmarks");
  for (int k = 0; k < 8; ++k)
    kit.landmarks_ibug68[k] = kJawlineRight[k], kit.landmarks_ibug68[9 + k] = kJawlineLeft[k];
  for (int v : read_index_list(indices, "idx_to_rigid_verts", indices_path))
    if (v < n) kit.rigid_vertices.push_back(v);
  kit.contour_right = kExtendedJawRight;
  kit.contour_left = kExtendedJawLeft;
  for (const auto* list : {&kit.landmarks_ibug68, &kit.contour_right, &kit.contour_left})
    for (int v : *list)
      if (v < 0 || v >= n)
        throw Error({indices_path, {}, "landmarks"}, "vertex " + std::to_string(v) +
                                                         " lies outside the " +
                                                         region_name(region) + " face region");
  if (!indices.contains("expressions") || !indices["expressions"].is_array())
    throw Error({indices_path, {}, "expressions"}, "missing or not a list");
  for (const auto& name : indices["expressions"])
    kit.expression_names.push_back(name.get<std::string>());

  // Read the neutral and every morph target; keep the region rows.
  const std::string neutral_path = folder + "/generic_neutral_mesh.obj";
  const ObjMesh neutral = read_obj(neutral_path);
  const Eigen::Index total_vertices = neutral.vertices.cols();
  if (total_vertices < n)
    throw Error({neutral_path, {}, {}}, "has fewer vertices than the face region");
  kit.neutral = neutral.vertices.leftCols(n).cast<double>();

  std::vector<std::string> target_paths;
  for (int i = 0; i < identity_count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/identity%03d.obj", i);
    target_paths.push_back(folder + name);
  }
  for (const auto& name : kit.expression_names)
    target_paths.push_back(folder + "/" + name + ".obj");
  std::vector<Eigen::Matrix3Xd> deltas(target_paths.size());
  parallel_for(static_cast<int>(target_paths.size()), [&](int i) {
    const ObjMesh target = read_obj(target_paths[i]);
    if (target.vertices.cols() != total_vertices)
      throw Error({target_paths[i], {}, {}}, "has " + std::to_string(target.vertices.cols()) +
                                                 " vertices, the neutral mesh has " +
                                                 std::to_string(total_vertices));
    deltas[i] = target.vertices.leftCols(n).cast<double>() - kit.neutral;
  });
  kit.identity_modes.assign(deltas.begin(), deltas.begin() + identity_count);
  kit.expression_deltas.assign(deltas.begin() + identity_count, deltas.end());

  std::vector<Eigen::Vector3i> triangles;
  for (const auto& polygon : neutral.polygons) {
    bool inside = true;
    for (int v : polygon) inside = inside && v < n;
    if (!inside) continue;
    for (size_t k = 1; k + 1 < polygon.size(); ++k)  // fan: quads become two triangles
      triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
  }
  kit.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (size_t t = 0; t < triangles.size(); ++t)
    kit.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  return kit;
}

}  // namespace mien
