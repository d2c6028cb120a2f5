// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/tetgen_backend.h"

#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

/// An anonymous temporary file, read and written through its descriptor.
class TempFile {
 public:
  TempFile() : file_(std::tmpfile()) {}
  ~TempFile() {
    if (file_) std::fclose(file_);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  bool ok() const { return file_ != nullptr; }
  int fd() const { return fileno(file_); }
  std::string read_all(std::size_t limit) const {
    std::string s;
    if (!file_ || lseek(fd(), 0, SEEK_SET) < 0) return s;
    char buf[1 << 16];
    for (ssize_t n; s.size() < limit && (n = ::read(fd(), buf, sizeof buf)) > 0;) s.append(buf, static_cast<std::size_t>(n));
    return s;
  }

 private:
  std::FILE* file_;
};

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

const char* code_meaning(int code) {
  switch (code) {
    case 1: return "out of memory";
    case 2: return "internal error in TetGen";
    case 3: return "the surface intersects itself";
    case 4: return "a very small input feature (points or faces closer than TetGen's tolerance)";
    case 5: return "two very close input facets";
    case 10: return "input error";
  }
  return "unknown TetGen error code";
}

std::string squeeze(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

}  // namespace

Expected<TetgenOutput> tetgen_tetrahedralize(const TetgenInput& input) {
  VTM_REQUIRE(std::isfinite(input.radius_edge) && input.radius_edge >= 0, "tetgen_tetrahedralize: bad radius_edge");
  VTM_REQUIRE(std::isfinite(input.max_volume) && input.max_volume >= 0, "tetgen_tetrahedralize: bad max_volume");
  const std::size_t n = input.points.size();
  for (const auto& t : input.triangles)
    for (std::uint32_t v : t) VTM_REQUIRE(v < n, "tetgen_tetrahedralize: triangle index out of range");

  tetgenio in, out;  // their destructors free with delete[]: allocate with new[]
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(n);
  in.pointlist = new REAL[3 * n];
  for (std::size_t i = 0; i < n; ++i) {
    in.pointlist[3 * i] = input.points[i].x;
    in.pointlist[3 * i + 1] = input.points[i].y;
    in.pointlist[3 * i + 2] = input.points[i].z;
  }
  in.numberoffacets = static_cast<int>(input.triangles.size());
  in.facetlist = new tetgenio::facet[input.triangles.size()];
  for (std::size_t f = 0; f < input.triangles.size(); ++f) {
    tetgenio::facet& fc = in.facetlist[f];
    tetgenio::init(&fc);
    fc.numberofpolygons = 1;
    fc.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&fc.polygonlist[0]);
    fc.polygonlist[0].numberofvertices = 3;
    fc.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) fc.polygonlist[0].vertexlist[k] = static_cast<int>(input.triangles[f][k]);
  }

  for (const auto& h : input.holes)
    VTM_REQUIRE(std::isfinite(h.x) && std::isfinite(h.y) && std::isfinite(h.z), "tetgen_tetrahedralize: bad hole point");
  if (!input.holes.empty()) {
    in.numberofholes = static_cast<int>(input.holes.size());
    in.holelist = new REAL[3 * input.holes.size()];
    for (std::size_t i = 0; i < input.holes.size(); ++i) {
      in.holelist[3 * i] = input.holes[i].x;
      in.holelist[3 * i + 1] = input.holes[i].y;
      in.holelist[3 * i + 2] = input.holes[i].z;
    }
  }

  // The switches select the modes; the bounds are set afterwards at full precision.
  std::string switches = "pYJQz";
  if (input.radius_edge > 0) switches += "q2";
  if (input.max_volume > 0) switches += "a1";
  tetgenbehavior b;
  if (!b.parse_commandline(switches.data())) throw ContractError("tetgen_tetrahedralize: switches rejected: " + switches);
  if (input.radius_edge > 0) b.minratio = input.radius_edge;
  if (input.max_volume > 0) b.maxvolume = input.max_volume;

  // TetGen runs in a child process: a failure is a crash there, never here (see the header).
  TempFile said, blob;
  if (!said.ok() || !blob.ok()) throw IoError("tetgen_tetrahedralize: cannot create a temporary file");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw IoError("tetgen_tetrahedralize: cannot fork");
  if (pid == 0) {
    // The parent's crash handlers (a test framework's, the CLI's) must not run here.
    for (int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
    dup2(said.fd(), 1);
    dup2(said.fd(), 2);
    int code = 0;
    try {
      tetrahedralize(&b, &in, &out);
    } catch (int c) {
      code = c > 0 && c < 100 ? c : 99;
    } catch (...) {
      code = 99;
    }
    std::fflush(stdout);
    if (code != 0) _exit(code);
    const std::int64_t np = out.numberofpoints, nt = out.numberoftetrahedra, corners = out.numberofcorners;
    bool ok = write_all(blob.fd(), &np, sizeof np) && write_all(blob.fd(), &nt, sizeof nt) &&
              write_all(blob.fd(), &corners, sizeof corners) &&
              write_all(blob.fd(), out.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(np)) &&
              write_all(blob.fd(), out.tetrahedronlist, sizeof(int) * static_cast<std::size_t>(corners * nt));
    _exit(ok ? 0 : 98);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw IoError("tetgen_tetrahedralize: waitpid failed");
  const std::string size_note =
      " on " + std::to_string(n) + " points and " + std::to_string(input.triangles.size()) + " triangles";
  if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0)) {
    const std::string printed = squeeze(said.read_all(16384));
    const std::string tail = printed.empty() ? std::string() : "; TetGen said: " + printed;
    if (WIFSIGNALED(status))
      return Diagnostic{"tetgen",
                        "tetgen_tetrahedralize: TetGen failed" + size_note + " and died of signal " +
                            std::to_string(WTERMSIG(status)) +
                            " (libtet 1.5 frees its memory twice when it throws: hexmesh/tetgen_backend.h)" + tail,
                        {"signal " + std::to_string(WTERMSIG(status))}};
    const int code = WEXITSTATUS(status);
    if (code == 98) throw IoError("tetgen_tetrahedralize: cannot write TetGen's result to a temporary file");
    return Diagnostic{"tetgen",
                      "tetgen_tetrahedralize: TetGen failed with code " + std::to_string(code) + " (" +
                          code_meaning(code) + ")" + size_note + tail,
                      {std::to_string(code)}};
  }

  const std::string data = blob.read_all(std::string::npos);
  std::int64_t np = 0, nt = 0, corners = 0;
  const std::size_t head = 3 * sizeof(std::int64_t);
  if (data.size() >= head) {
    std::memcpy(&np, data.data(), sizeof np);
    std::memcpy(&nt, data.data() + 8, sizeof nt);
    std::memcpy(&corners, data.data() + 16, sizeof corners);
  }
  const std::size_t want = head + sizeof(REAL) * 3 * static_cast<std::size_t>(np) +
                           sizeof(int) * static_cast<std::size_t>(corners * nt);
  if (data.size() < head || corners < 4 || data.size() != want)
    throw IoError("tetgen_tetrahedralize: TetGen's result is truncated");
  TetgenOutput result;
  result.points.resize(static_cast<std::size_t>(np));
  const char* p = data.data() + head;
  for (auto& pt : result.points) {
    double xyz[3];
    std::memcpy(xyz, p, sizeof xyz);
    p += sizeof xyz;
    pt = {xyz[0], xyz[1], xyz[2]};
  }
  bool kept = result.points.size() >= n;
  for (std::size_t i = 0; kept && i < n; ++i) kept = result.points[i] == input.points[i];
  if (!kept)
    return Diagnostic{"tetgen_moved", "tetgen_tetrahedralize: TetGen did not keep the input points in place (" +
                                          std::to_string(result.points.size()) + " output points for " +
                                          std::to_string(n) + " input points)",
                      {}};
  result.tets.resize(static_cast<std::size_t>(nt));
  for (auto& t : result.tets) {
    int v[64];
    std::memcpy(v, p, sizeof(int) * static_cast<std::size_t>(corners));
    p += sizeof(int) * static_cast<std::size_t>(corners);
    for (int k = 0; k < 4; ++k) t[k] = static_cast<std::uint32_t>(v[k]);
  }
  return result;
}

}  // namespace vtm::hexmesh
