// The .off and .obj readers of mesh_file.h. Both read line by line: a line is split into
// at most kMaxTokens tokens, numbers are read with std::from_chars (no locale, no octal, no
// hex), every index is checked against the vertices read so far, and the edges of each face
// (its consecutive corners, and the last to the first) are merged once at the end.
#include "fileformats/mesh_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "fileformats/input_file.h"

namespace msd::meshfile {

namespace {

constexpr std::size_t kMaxTokens = 4096;  // on one line: a face of 4,095 corners
constexpr std::size_t kEcho = 80;         // characters of a token echoed in an error

std::string Echo(std::string_view t) {
  return t.size() <= kEcho ? std::string(t) : std::string(t.substr(0, kEcho)) + "…";
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& path, const Limits& limits)
      : text_(text), path_(path), limits_(limits) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw MeshError(path_ + ":" + std::to_string(line_) + ": " + field + ": " + what);
  }

  // The next line's tokens, less a '#' comment; false at the end of the text.
  bool Next() {
    tokens_.clear();
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && IsSpace(line[i])) ++i;
      if (i == line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && !IsSpace(line[i])) ++i;
      if (tokens_.size() == kMaxTokens)
        Fail("line", "more than " + std::to_string(kMaxTokens) + " values on one line");
      tokens_.push_back(line.substr(start, i - start));
    }
    return true;
  }
  // The next line with tokens.
  bool NextNonEmpty() {
    while (Next())
      if (!tokens_.empty()) return true;
    return false;
  }

  const std::vector<std::string_view>& Tokens() const { return tokens_; }
  int Line() const { return line_; }

  double Number(std::string_view t, const std::string& field) const {
    double v = 0;
    const char* b = t.data();
    const char* e = t.data() + t.size();
    if (b != e && *b == '+') ++b;  // from_chars refuses a leading '+'
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc::result_out_of_range || (r.ptr == e && !std::isfinite(v)))
      Fail(field, "'" + Echo(t) + "' is not a finite number");
    if (r.ec != std::errc() || r.ptr != e || b == e)
      Fail(field, "'" + Echo(t) + "' is not a number");
    return v;
  }
  long long Integer(std::string_view t, const std::string& field) const {
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec == std::errc::result_out_of_range) Fail(field, "'" + Echo(t) + "' is out of range");
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty())
      Fail(field, "'" + Echo(t) + "' is not a whole number");
    return v;
  }

  Mesh& Out() { return mesh_; }

  void AddVertex(std::array<double, 3> p, const std::string& field) {
    if (static_cast<long long>(mesh_.vertices.size()) >= limits_.maxVertices)
      Fail(field, "more than " + std::to_string(limits_.maxVertices) + " vertices");
    mesh_.vertices.push_back(p);
  }
  // A face's corners (closed) or a polyline's (open), as vertex indices already checked.
  void AddCorners(const std::vector<int>& c, bool closed, const std::string& field) {
    if (static_cast<long long>(corners_.size() + c.size()) > limits_.maxCorners)
      Fail(field, "more than " + std::to_string(limits_.maxCorners) + " corners in all");
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!closed && i + 1 == c.size()) break;
      const int a = c[i], b = c[(i + 1) % c.size()];
      if (a == b)
        Fail(field, "vertex " + std::to_string(a) + " follows itself (a degenerate edge)");
      corners_.push_back({std::min(a, b), std::max(a, b)});
    }
    ++mesh_.faces;
  }
  Mesh Finish() {
    std::sort(corners_.begin(), corners_.end());
    corners_.erase(std::unique(corners_.begin(), corners_.end()), corners_.end());
    if (static_cast<long long>(corners_.size()) > limits_.maxEdges)
      Fail("edges",
           std::to_string(corners_.size()) + " edges; at most " + std::to_string(limits_.maxEdges));
    mesh_.edges = std::move(corners_);
    return std::move(mesh_);
  }

 private:
  static bool IsSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  }

  std::string_view text_;
  const std::string& path_;
  Limits limits_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::vector<std::string_view> tokens_;
  Mesh mesh_;
  std::vector<std::array<int, 2>> corners_;
};

}  // namespace

Mesh ParseOff(std::string_view text, const std::string& path, const Limits& limits) {
  Reader r(text, path, limits);
  // "OFF", then "V F E" on its line or the next (E, the edge count, is not trusted and not
  // used).
  if (!r.NextNonEmpty() || r.Tokens()[0] != "OFF" ||
      (r.Tokens().size() != 1 && r.Tokens().size() != 4))
    r.Fail("header", "an .off file starts with OFF (and optionally its 3 counts)");
  std::vector<std::string_view> c(r.Tokens().begin() + 1, r.Tokens().end());
  if (c.empty()) {
    if (!r.NextNonEmpty()) r.Fail("counts", "missing (vertices faces edges)");
    c = r.Tokens();
  }
  if (c.size() != 3) r.Fail("counts", "needs 3 values (vertices faces edges)");
  const long long nv = r.Integer(c[0], "counts.vertices");
  const long long nf = r.Integer(c[1], "counts.faces");
  const long long ne = r.Integer(c[2], "counts.edges");
  if (nv < 0 || nv > limits.maxVertices)
    r.Fail("counts.vertices",
           std::to_string(nv) + " is not from 0 to " + std::to_string(limits.maxVertices));
  if (nf < 0 || nf > limits.maxCorners)
    r.Fail("counts.faces",
           std::to_string(nf) + " is not from 0 to " + std::to_string(limits.maxCorners));
  if (ne < 0) r.Fail("counts.edges", std::to_string(ne) + " is negative");
  for (long long i = 0; i < nv; ++i) {
    const std::string field = "vertex " + std::to_string(i);
    if (!r.NextNonEmpty())
      r.Fail(field, "missing: the file ends after " + std::to_string(i) + " of " +
                        std::to_string(nv) + " vertices");
    if (r.Tokens().size() != 3) r.Fail(field, "needs 3 coordinates (x y z)");
    r.AddVertex({r.Number(r.Tokens()[0], field + ".x"), r.Number(r.Tokens()[1], field + ".y"),
                 r.Number(r.Tokens()[2], field + ".z")},
                field);
  }
  std::vector<int> corners;
  for (long long i = 0; i < nf; ++i) {
    const std::string field = "face " + std::to_string(i);
    if (!r.NextNonEmpty())
      r.Fail(field, "missing: the file ends after " + std::to_string(i) + " of " +
                        std::to_string(nf) + " faces");
    const auto& t = r.Tokens();
    const long long k = r.Integer(t[0], field + ".count");
    if (k < 3) r.Fail(field + ".count", std::to_string(k) + " corners; a face needs at least 3");
    // After the k indices, an optional colour: 3 or 4 numbers, read and ignored.
    const long long extra = static_cast<long long>(t.size()) - 1 - k;
    if (extra != 0 && extra != 3 && extra != 4)
      r.Fail(field, "has " + std::to_string(t.size() - 1) + " values after its count " +
                        std::to_string(k) + " (its indices, then an optional colour of 3 or 4)");
    corners.clear();
    for (long long j = 0; j < k; ++j) {
      const std::string f = field + ".index " + std::to_string(j);
      const long long v = r.Integer(t[1 + j], f);
      if (v < 0 || v >= nv)
        r.Fail(f, std::to_string(v) + " is not a vertex (0 to " + std::to_string(nv - 1) + ")");
      corners.push_back(static_cast<int>(v));
    }
    for (long long j = 0; j < extra; ++j) r.Number(t[1 + k + j], field + ".colour");
    r.AddCorners(corners, true, field);
  }
  if (r.NextNonEmpty())
    r.Fail("end", "more lines after the " + std::to_string(nf) + " faces the counts announce");
  return r.Finish();
}

namespace {

// A face corner: v, v/vt, v//vn or v/vt/vn, each an integer (vt may be empty only in v//vn).
bool IsObjCorner(std::string_view corner) {
  auto isInteger = [](std::string_view s) {
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.remove_prefix(1);
    return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
  };
  std::string_view parts[4];
  std::size_t n = 0;
  for (std::size_t from = 0;; ++n) {
    const std::size_t slash = corner.find('/', from);
    if (n == 3) return false;  // more than two slashes
    parts[n] = corner.substr(from, slash == std::string_view::npos ? slash : slash - from);
    if (slash == std::string_view::npos) break;
    from = slash + 1;
  }
  if (!isInteger(parts[0])) return false;
  if (n == 1) return isInteger(parts[1]);                                               // v/vt
  if (n == 2) return (parts[1].empty() || isInteger(parts[1])) && isInteger(parts[2]);  // v//vn
  return true;
}

}  // namespace

Mesh ParseObj(std::string_view text, const std::string& path, const Limits& limits) {
  Reader r(text, path, limits);
  std::vector<int> corners;
  while (r.Next()) {
    const auto& t = r.Tokens();
    if (t.empty()) continue;
    const std::string_view kind = t[0];
    if (kind == "v") {
      // x y [z [w]]: w, a rational weight, is read and ignored; no z is z = 0.
      if (t.size() < 3 || t.size() > 5) r.Fail("v", "needs 2 to 4 coordinates (x y [z [w]])");
      std::array<double, 3> p{r.Number(t[1], "v.x"), r.Number(t[2], "v.y"), 0.0};
      if (t.size() >= 4) p[2] = r.Number(t[3], "v.z");
      if (t.size() == 5) r.Number(t[4], "v.w");
      r.AddVertex(p, "v");
    } else if (kind == "f" || kind == "l") {
      const std::string field(kind);
      const std::size_t need = kind == "f" ? 3 : 2;
      if (t.size() - 1 < need)
        r.Fail(field, std::to_string(t.size() - 1) + " corners; " +
                          (kind == "f" ? "a face needs at least 3" : "a line needs at least 2"));
      const long long nv = static_cast<long long>(r.Out().vertices.size());
      corners.clear();
      for (std::size_t j = 1; j < t.size(); ++j) {
        // v, v/vt, v//vn or v/vt/vn: the vertex is before the first '/'.
        const std::string_view ref = t[j].substr(0, t[j].find('/'));
        const std::string f = field + ".index " + std::to_string(j - 1);
        if (!IsObjCorner(t[j]))  // H22: 1/2/3/4 and 3/ were taken
          r.Fail(f, "'" + Echo(t[j]) + "' is not v, v/vt, v//vn or v/vt/vn");
        long long v = r.Integer(ref, f);
        // 1 is the first vertex, -1 the last read so far.
        const long long at = v > 0 ? v - 1 : nv + v;
        if (v == 0 || at < 0 || at >= nv)
          r.Fail(f, std::to_string(v) + " is not a vertex read so far (" + std::to_string(nv) +
                        " vertices; 1 to " + std::to_string(nv) + " or -1 to -" +
                        std::to_string(nv) + ")");
        corners.push_back(static_cast<int>(at));
      }
      r.AddCorners(corners, kind == "f", field);
    } else if (kind == "vt" || kind == "vn" || kind == "vp" || kind == "g" || kind == "o" ||
               kind == "s" || kind == "usemtl" || kind == "mtllib") {
      continue;  // texture, normals, groups and materials: not physics
    } else {
      r.Fail("statement",
             "'" + Echo(kind) + "' is not v, f, l, vt, vn, vp, g, o, s, usemtl or mtllib");
    }
  }
  return r.Finish();
}

Mesh ReadMeshFile(const std::string& path, const Limits& limits) {
  std::string ext;
  if (const auto dot = path.rfind('.'); dot != std::string::npos) ext = path.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".off" && ext != ".obj") throw MeshError(path + ":0: file: not an .off or .obj file");
  std::string text, why;
  if (!render::ReadInputFile(path, static_cast<std::uint64_t>(limits.maxFileBytes), text, why)) {
    if (why.starts_with("cannot open")) throw MeshError(path + ":0: file: cannot open");
    if (why.starts_with("is ") && why.find("bytes") != std::string::npos)
      throw MeshError(path + ":0: file: larger than " + std::to_string(limits.maxFileBytes >> 20) +
                      " MB (" + why.substr(3) + ")");
    throw MeshError(path + ":0: file: " + why);
  }
  return ext == ".off" ? ParseOff(text, path, limits) : ParseObj(text, path, limits);
}

}  // namespace msd::meshfile
