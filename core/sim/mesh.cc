#include "core/sim/mesh.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace floorwatch::sim {

void TriangleMesh::Append(const TriangleMesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

void TriangleMesh::Transform(const Eigen::Affine3f& T) {
  for (auto& v : vertices) v = T * v;
  if (T.linear().determinant() < 0) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
  }
}

Eigen::AlignedBox3f TriangleMesh::Bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

TriangleMesh MakeBox(const Eigen::Vector3f& size) {
  TriangleMesh m;
  const Eigen::Vector3f h = size * 0.5f;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  }
  // Faces as quads (outward, CCW seen from outside).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

TriangleMesh MakeCylinder(float radius, float length, int segments) {
  TriangleMesh m;
  const float h = length * 0.5f;
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * static_cast<float>(M_PI) * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.f, 0.f, -h);
  m.vertices.emplace_back(0.f, 0.f, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * j, b1 = 2 * j + 1;
    m.triangles.emplace_back(a0, b0, b1);
    m.triangles.emplace_back(a0, b1, a1);
    m.triangles.emplace_back(bottom, b0, a0);
    m.triangles.emplace_back(bottom + 1, a1, b1);
  }
  return m;
}

TriangleMesh MakeEllipsoid(const Eigen::Vector3f& radii, int rings, int segments) {
  TriangleMesh m;
  for (int r = 0; r <= rings; ++r) {
    const float phi = static_cast<float>(M_PI) * r / rings;  // 0 = top
    for (int s = 0; s < segments; ++s) {
      const float th = 2.0f * static_cast<float>(M_PI) * s / segments;
      m.vertices.emplace_back(radii.x() * std::sin(phi) * std::cos(th),
                              radii.y() * std::sin(phi) * std::sin(th), radii.z() * std::cos(phi));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int s1 = (s + 1) % segments;
      const int a = r * segments + s, b = r * segments + s1;
      const int c = (r + 1) * segments + s, d = (r + 1) * segments + s1;
      if (r > 0) m.triangles.emplace_back(a, c, b);
      if (r + 1 < rings) m.triangles.emplace_back(b, c, d);
    }
  }
  return m;
}

absl::StatusOr<TriangleMesh> ReadObjGroup(const std::string& path, const std::string& group,
                                          float scale, std::vector<int>* original_index,
                                          std::vector<Eigen::Vector3f>* all_vertices) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::vector<Eigen::Vector3f> verts;
  std::vector<std::vector<int>> faces;
  std::string line, current;
  bool found = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.size() < 2) continue;
    if (line[0] == 'v' && line[1] == ' ') {
      float x, y, z;
      if (std::sscanf(line.c_str() + 2, "%f %f %f", &x, &y, &z) != 3) {
        return absl::InvalidArgumentError(absl::StrCat(path, ":", line_no, ": malformed vertex"));
      }
      verts.emplace_back(x * scale, y * scale, z * scale);
    } else if (line[0] == 'g' && line[1] == ' ') {
      current = line.substr(2);
      while (!current.empty() && (current.back() == '\r' || current.back() == ' ')) {
        current.pop_back();
      }
      if (current == group) found = true;
    } else if (line[0] == 'f' && line[1] == ' ' && current == group) {
      std::istringstream ss(line.substr(2));
      std::string tok;
      std::vector<int> f;
      while (ss >> tok) {
        const int idx = std::atoi(tok.c_str());
        if (idx == 0) {
          return absl::InvalidArgumentError(absl::StrCat(path, ":", line_no, ": malformed face"));
        }
        f.push_back(idx > 0 ? idx - 1 : static_cast<int>(verts.size()) + idx);
      }
      if (f.size() < 3) {
        return absl::InvalidArgumentError(absl::StrCat(path, ":", line_no, ": face with < 3 vertices"));
      }
      faces.push_back(std::move(f));
    }
  }
  if (!found || faces.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": no faces in group '", group, "'"));
  }
  std::vector<int> remap(verts.size(), -1);
  TriangleMesh mesh;
  std::vector<int> orig;
  for (const auto& f : faces) {
    for (int i : f) {
      if (i < 0 || i >= static_cast<int>(verts.size())) {
        return absl::InvalidArgumentError(absl::StrCat(path, ": face index out of range"));
      }
      if (remap[i] < 0) {
        remap[i] = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(verts[i]);
        orig.push_back(i);
      }
    }
    for (size_t k = 1; k + 1 < f.size(); ++k) {
      mesh.triangles.emplace_back(remap[f[0]], remap[f[k]], remap[f[k + 1]]);
    }
  }
  if (original_index) *original_index = std::move(orig);
  if (all_vertices) *all_vertices = std::move(verts);
  return mesh;
}

}  // namespace floorwatch::sim
