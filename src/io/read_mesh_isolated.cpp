#include "hexdual/io/read_mesh_isolated.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <mutex>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <new>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "hexdual/io/ovm.h"
#include "netcdf_lock.h"

namespace hexdual {

namespace {

using nlohmann::json;

template <class H>
json indices(const std::vector<H>& handles) {
  json out = json::array();
  for (H h : handles) out.push_back(h.index());
  return out;
}

template <class H>
std::vector<H> handles(const json& indices) {
  std::vector<H> out;
  for (const json& i : indices) out.push_back(H(i.get<std::uint32_t>()));
  return out;
}

json numbers_json(const FileNumbers& numbers) {
  return {{"noun", numbers.noun}, {"first", numbers.first}, {"numbers", numbers.numbers}, {"count", numbers.count},
          {"retired", numbers.retired}};
}

FileNumbers numbers_from_json(const json& numbers) {
  return {numbers.at("noun").get<std::string>(), numbers.at("first").get<std::uint64_t>(),
          numbers.at("numbers").get<std::vector<std::uint64_t>>(), numbers.at("count").get<std::size_t>(),
          numbers.at("retired").get<std::uint64_t>()};
}

// CBOR of `value` as text bytes: names and messages go through byte for byte, UTF-8 or not.
std::string cbor(const json& value) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(value);
  return {bytes.begin(), bytes.end()};
}

json from_cbor(std::string_view bytes) { return json::from_cbor(bytes.begin(), bytes.end()); }

// The child's answer: "M", the length of the report, a newline, the report (CBOR) and the mesh (OVM); or "P"
// (a ParseError: source, line, message as CBOR), "E" (another error's message) or "N" (out of memory).
std::string answer(const std::filesystem::path& path, const ReadOptions& options) {
  try {
    const ReadResult read = read_mesh(path, options);
    json report{{"format", read.report.format}, {"skipped", read.report.skipped}, {"named_labels", read.report.named_labels}};
    json findings = json::array();
    for (const Finding& f : read.report.findings)
      findings.push_back({{"severity", static_cast<int>(f.severity)}, {"code", f.code}, {"message", f.message},
                          {"vertices", indices(f.vertices)}, {"edges", indices(f.edges)}, {"quads", indices(f.quads)},
                          {"hexes", indices(f.hexes)}, {"file_elements", f.file_elements}});
    report["findings"] = findings;
    report["vertex_numbers"] = numbers_json(read.report.vertex_numbers);
    report["hex_numbers"] = numbers_json(read.report.hex_numbers);
    report["vertex_numbers_are_ids"] = read.report.vertex_numbers_are_ids;
    report["hex_numbers_are_ids"] = read.report.hex_numbers_are_ids;
    const LabelNames& names = read.report.label_names;
    report["label_names"] = {{"vertices", names.vertices}, {"quads", names.quads}, {"hexes", names.hexes}};
    report["hex_element_type"] = read.report.hex_element_type;
    const std::string report_bytes = cbor(report);
    std::ostringstream out;
    out << 'M' << report_bytes.size() << '\n' << report_bytes;
    write_ovm(out, read.mesh);
    return out.str();
  } catch (const ParseError& error) {
    return "P" + cbor(json{{"source", error.source()}, {"line", error.line()}, {"message", error.message()}});
  } catch (const std::bad_alloc&) {
    return "N";
  } catch (const std::exception& error) {
    return std::string("E") + error.what();
  }
}

ReadResult from_answer(const std::string& text, const std::filesystem::path& path) {
  if (text.empty()) throw std::runtime_error(fmt::format("{}: reading it in a child process gave no answer", path.string()));
  const char kind = text.front();
  const std::string_view rest = std::string_view(text).substr(1);
  if (kind == 'P') {
    const json error = from_cbor(rest);
    throw ParseError(error.at("source").get<std::string>(), error.at("line").get<std::size_t>(), error.at("message").get<std::string>());
  }
  if (kind == 'N') throw std::bad_alloc();
  if (kind == 'E') throw std::runtime_error(std::string(rest));
  const std::size_t newline = rest.find('\n');
  std::size_t length = 0;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + std::min(newline, rest.size()), length);
  if (kind != 'M' || newline == std::string_view::npos || error != std::errc() || end != rest.data() + newline ||
      length > rest.size() - newline - 1)
    throw std::runtime_error(fmt::format("{}: reading it in a child process gave an answer that is cut short", path.string()));
  const json report = from_cbor(rest.substr(newline + 1, length));
  ReadResult result = read_ovm(rest.substr(newline + 1 + length), path.string());
  result.report = ReadReport{};
  result.report.format = report.at("format").get<std::string>();
  result.report.skipped = report.at("skipped").get<std::map<std::string, std::size_t>>();
  result.report.named_labels = report.at("named_labels").get<std::map<std::string, int>>();
  for (const json& f : report.at("findings")) {
    Finding finding;
    finding.severity = static_cast<Severity>(f.at("severity").get<int>());
    finding.code = f.at("code").get<std::string>();
    finding.message = f.at("message").get<std::string>();
    finding.vertices = handles<VertexHandle>(f.at("vertices"));
    finding.edges = handles<EdgeHandle>(f.at("edges"));
    finding.quads = handles<QuadHandle>(f.at("quads"));
    finding.hexes = handles<HexHandle>(f.at("hexes"));
    finding.file_elements = f.at("file_elements").get<std::vector<std::uint64_t>>();
    result.report.findings.push_back(std::move(finding));
  }
  result.report.vertex_numbers = numbers_from_json(report.at("vertex_numbers"));
  result.report.hex_numbers = numbers_from_json(report.at("hex_numbers"));
  result.report.vertex_numbers_are_ids = report.at("vertex_numbers_are_ids").get<bool>();
  result.report.hex_numbers_are_ids = report.at("hex_numbers_are_ids").get<bool>();
  const json& names = report.at("label_names");
  for (auto [kind, map] : {std::pair{"vertices", &result.report.label_names.vertices},
                           std::pair{"quads", &result.report.label_names.quads},
                           std::pair{"hexes", &result.report.label_names.hexes}})
    *map = names.at(kind).get<std::map<int, std::string>>();
  result.report.hex_element_type = report.at("hex_element_type").get<std::string>();
  return result;
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Everything the child writes, until it closes the pipe or the time is up (then false). `waiting` is called
// about once a second.
bool read_all(int fd, std::chrono::steady_clock::time_point deadline, const std::function<void()>& waiting,
              std::string& text) {
  std::array<char, 1 << 16> buffer{};
  auto next_call = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (true) {
    const auto now = std::chrono::steady_clock::now();
    if (waiting && now >= next_call) {
      waiting();
      next_call = now + std::chrono::seconds(1);
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
    if (left.count() <= 0) return false;
    pollfd watched{fd, POLLIN, 0};
    const int ready = ::poll(&watched, 1, static_cast<int>(std::min<long long>(left.count(), 250)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
}

// Ends the child: killed unless it finished, then reaped. Its exit status.
int end_child(pid_t child, bool finished) {
  if (!finished) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// The child: read_mesh, its answer down the pipe, _exit. Nothing of the caller runs here: no handler of its
// (an interpreter's fault handler would print its own traceback), no file of its but the pipe, no return
// into its code whatever is thrown.
[[noreturn]] void run_child(const std::filesystem::path& path, const ReadOptions& read, pid_t parent, int answer_fd) {
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(signal, SIG_DFL);
  // Ctrl-C keeps the caller's meaning: a CLI ends with its child, an interpreter stops the wait
  // (ChildReadOptions::waiting) and kills it. A child whose caller has died is killed too.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  if (answer_fd > 3) ::close_range(3, static_cast<unsigned>(answer_fd) - 1, 0);
  ::close_range(static_cast<unsigned>(answer_fd) + 1, ~0U, 0);
  try {
    ReadOptions options = read;
    options.progress = nullptr;  // the caller's, perhaps an interpreter's: not to be run here
    write_all(answer_fd, answer(path, options));
  } catch (...) {
    ::_exit(3);  // no answer: the caller reports it
  }
  ::_exit(0);
}

}  // namespace

bool is_hdf5_file(const std::filesystem::path& path) {
  // A pipe cannot be looked into without taking what it holds from the reader that follows (and HDF5 is
  // no stream format): only a regular file is sniffed.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  constexpr std::string_view signature("\x89HDF\r\n\x1a\n", 8);
  for (std::streamoff offset : {0, 512, 1024, 2048}) {
    std::array<char, 8> head{};
    in.clear();
    in.seekg(offset);
    if (!in.read(head.data(), head.size())) return false;
    if (std::string_view(head.data(), head.size()) == signature) return true;
  }
  return false;
}

ReadResult read_mesh_in_child(const std::filesystem::path& path, const ReadOptions& read, const ChildReadOptions& child_options) {
  std::array<int, 2> pipe_ends{};
  pid_t child = -1;
  {
    // Held from the pipe to the fork and the close of its write end: no child forked by another thread
    // here inherits this pipe (its end-of-file would wait for that child), and none starts with libnetcdf's
    // state half-changed by a read in another thread.
    const std::lock_guard<std::mutex> lock(detail::netcdf_lock());
    if (::pipe(pipe_ends.data()) != 0)
      throw std::runtime_error(fmt::format("{}: cannot make a pipe: {}", path.string(), std::strerror(errno)));
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    child = ::fork();
    if (child < 0) {
      ::close(pipe_ends[0]);
      ::close(pipe_ends[1]);
      throw std::runtime_error(fmt::format("{}: cannot start a process to read it: {}", path.string(), std::strerror(errno)));
    }
    if (child == 0) {
      detail::netcdf_lock().unlock();  // the child's copy, locked by this same thread: read_mesh takes it again
      run_child(path, read, parent, pipe_ends[1]);
    }
    ::close(pipe_ends[1]);
  }
  std::string text;
  bool finished = false;
  try {
    finished = read_all(pipe_ends[0], std::chrono::steady_clock::now() + child_options.timeout, child_options.waiting, text);
  } catch (...) {
    ::close(pipe_ends[0]);
    (void)end_child(child, false);
    throw;
  }
  ::close(pipe_ends[0]);
  const int status = end_child(child, finished);
  if (!finished)
    throw std::runtime_error(fmt::format("{}: reading it did not finish in {} s; the HDF5 library may be stuck on a "
                                         "damaged file", path.string(), child_options.timeout.count()));
  if (WIFSIGNALED(status))
    throw std::runtime_error(fmt::format("{}: the HDF5 library crashed reading it ({}): the file is damaged",
                                         path.string(), strsignal(WTERMSIG(status))));
  return from_answer(text, path);
}

ReadResult read_mesh_isolated(const std::filesystem::path& path, const ReadOptions& options) {
  if (!is_hdf5_file(path)) return read_mesh(path, options);
  std::error_code error;
  const auto megabytes = static_cast<long long>(std::filesystem::file_size(path, error) >> 20);
  ChildReadOptions child;
  child.timeout = std::chrono::seconds(60 + 5 * (error ? 0 : megabytes));
  if (options.progress) child.waiting = [&options] { options.progress(0.0); };
  ReadResult result = read_mesh_in_child(path, options, child);
  if (options.progress) options.progress(1.0);
  return result;
}

}  // namespace hexdual
