// The hostile-input catalogue: every row of tests/hostile/catalogue.tsv runs the real
// sliderlab binary in a fresh folder, with a timeout, and is checked for its exit code, a
// fragment of its message, a one-line stderr and that it leaves nothing behind.
//
//   catalogue.tsv → [expand the row: setup files, arguments] → sliderlab in ROOT/work
//     → exit code, stdout, stderr, the files under ROOT → one verdict per row
//
// Row format (tab-separated): id, exit code, fragment ("out:" checks stdout, else
// stderr; "-" none), paths the row may leave (comma-separated, relative to the work
// folder; "-" none), setup (";"-separated actions; "-" none), then the arguments, split
// at single spaces. In arguments and setup text: \s space, \t tab, \n newline, \\ a
// backslash, \xHH a byte, '' an empty argument, @S the source folder, @W the work folder,
// @rep[N,TEXT] TEXT repeated N times.
//
// Setup actions: file:PATH=TEXT, dir:PATH, copy:FROM=PATH (FROM relative to the source
// folder, or @run / @compare: a run or compare folder made once for the suite),
// csv_drop:PATH=COLUMN, csv_dup:PATH=COLUMN, csv_head:PATH=LINES, truncate:PATH=BYTES,
// stdout:PATH (where the command's stdout goes, e.g. /dev/full), fake:PROGRAM=SHELL (a
// program of that name first on PATH, running the shell text: a failing gnuplot or ffmpeg).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

extern char** environ;

namespace sliderlab {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kTimeoutSeconds = 30;

struct Row {
  int line = 0;
  std::string id;
  int exit_code = 0;
  std::string fragment;  // empty: none
  bool fragment_on_stdout = false;
  std::vector<std::string> leaves;
  std::vector<std::string> setup;
  std::string args;
};

enum class Verdict { accepted, clear_error, crash, hang, wrong, unclear, left_files };

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::accepted:
      return "accepted";
    case Verdict::clear_error:
      return "clear error";
    case Verdict::crash:
      return "crash";
    case Verdict::hang:
      return "hang";
    case Verdict::wrong:
      return "wrong";
    case Verdict::unclear:
      return "unclear";
    case Verdict::left_files:
      return "left files";
  }
  return "?";
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// @S, @W, @rep[N,TEXT] and the backslash escapes
std::string expand(const std::string& text, const fs::path& work) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '@' && text.compare(i, 5, "@rep[") == 0) {
      const size_t comma = text.find(',', i);
      const size_t close = text.find(']', comma);
      const std::string repeated = expand(text.substr(comma + 1, close - comma - 1), work);
      for (long n = std::stol(text.substr(i + 5, comma - i - 5)); n > 0; --n) out += repeated;
      i = close;
    } else if (c == '@' && i + 1 < text.size() && text[i + 1] == 'S') {
      out += SLIDERLAB_SOURCE_DIR;
      ++i;
    } else if (c == '@' && i + 1 < text.size() && text[i + 1] == 'W') {
      out += work.string();
      ++i;
    } else if (c == '\\' && i + 1 < text.size()) {
      const char e = text[++i];
      if (e == 's') out += ' ';
      if (e == 't') out += '\t';
      if (e == 'n') out += '\n';
      if (e == '\\') out += '\\';
      if (e == 'x') {
        out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
        i += 2;
      }
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<std::string> arguments(const std::string& args, const fs::path& work) {
  std::vector<std::string> argv = {SLIDERLAB_BINARY};
  if (args.empty() || args == "-") return argv;
  for (const std::string& word : split(args, ' '))
    argv.push_back(word == "''" ? "" : expand(word, work));
  return argv;
}

std::vector<Row> load_catalogue() {
  std::ifstream in(SLIDERLAB_SOURCE_DIR + "/tests/hostile/catalogue.tsv");
  std::vector<Row> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line, '\t');
    if (cells.size() < 6) {
      ADD_FAILURE() << "catalogue.tsv:" << number << ": expected 6 cells, found " << cells.size();
      continue;
    }
    Row row;
    row.line = number;
    row.id = cells[0];
    row.exit_code = std::stoi(cells[1]);
    row.fragment = cells[2] == "-" ? "" : cells[2];
    if (row.fragment.rfind("out:", 0) == 0) {
      row.fragment_on_stdout = true;
      row.fragment.erase(0, 4);
    }
    if (cells[3] != "-") row.leaves = split(cells[3], ',');
    if (cells[4] != "-") row.setup = split(cells[4], ';');
    row.args = cells[5];
    rows.push_back(row);
  }
  return rows;
}

// the CSV at path with column `name` dropped or doubled
void edit_csv_column(const fs::path& path, const std::string& name, bool duplicate) {
  std::istringstream in(read_file(path));
  std::string line, out;
  long column = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells = split(line, ',');
    if (column < 0)
      for (size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == name) column = static_cast<long>(i);
    const auto at = cells.begin() + column;
    if (duplicate)
      cells.insert(at, *at);
    else
      cells.erase(at);
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += '\n';
  }
  write_file(path, out);
}

struct Fixtures {
  fs::path root;
  fs::path run, compare;
};

const Fixtures& fixtures() {
  static const Fixtures made = [] {
    Fixtures f;
    f.root = fs::temp_directory_path() / ("sliderlab_hostile_fixtures_" + std::to_string(getpid()));
    fs::remove_all(f.root);
    fs::create_directories(f.root);
    f.run = f.root / "run";
    f.compare = f.root / "compare";
    const std::string scenario = SLIDERLAB_SOURCE_DIR + "/scenarios/thesis/4_1_step.ini";
    const std::string common = " --scenario.duration=1 --no-plot -q --out ";
    EXPECT_EQ(
        std::system((SLIDERLAB_BINARY + " run " + scenario + common + f.run.string()).c_str()), 0);
    EXPECT_EQ(
        std::system(
            (SLIDERLAB_BINARY + " compare " + scenario + common + f.compare.string()).c_str()),
        0);
    return f;
  }();
  return made;
}

void copy_fixture(const std::string& from, const fs::path& to) {
  const fs::path source = from == "@run"       ? fixtures().run
                          : from == "@compare" ? fixtures().compare
                                               : fs::path(SLIDERLAB_SOURCE_DIR) / from;
  if (to.has_parent_path()) fs::create_directories(to.parent_path());
  fs::copy(source, to, fs::copy_options::recursive);
}

struct Setup {
  std::string stdout_path;  // "" for a file of its own
  std::string path_prefix;  // a folder of fake programs to put first on PATH
};

// runs the setup actions in work
Setup set_up(const Row& row, const fs::path& work) {
  Setup setup;
  std::string& stdout_path = setup.stdout_path;
  for (const std::string& action : row.setup) {
    const size_t colon = action.find(':');
    const std::string verb = action.substr(0, colon);
    const std::string rest = action.substr(colon + 1);
    const size_t equals = rest.find('=');
    const fs::path path = work / expand(rest.substr(0, equals), work);
    const std::string value =
        equals == std::string::npos ? "" : expand(rest.substr(equals + 1), work);
    if (verb == "file") {
      write_file(path, value);
    } else if (verb == "dir") {
      fs::create_directories(path);
    } else if (verb == "rm") {
      fs::remove_all(path);
    } else if (verb == "copy") {
      copy_fixture(rest.substr(0, equals), work / value);
    } else if (verb == "csv_drop" || verb == "csv_dup") {
      edit_csv_column(path, value, verb == "csv_dup");
    } else if (verb == "csv_head") {
      std::istringstream in(read_file(path));
      std::string line, kept;
      for (long n = std::stol(value); n > 0 && std::getline(in, line); --n) kept += line + "\n";
      write_file(path, kept);
    } else if (verb == "truncate") {
      fs::resize_file(path, std::stoul(value));
    } else if (verb == "stdout") {
      stdout_path = expand(rest, work);
    } else if (verb == "fake") {
      const fs::path bin = work.parent_path() / "bin";
      write_file(bin / rest.substr(0, equals), "#!/bin/sh\n" + value + "\n");
      fs::permissions(bin / rest.substr(0, equals), fs::perms::owner_all);
      setup.path_prefix = bin.string() + ":";
    } else {
      ADD_FAILURE() << "catalogue.tsv:" << row.line << ": unknown setup action '" << verb << "'";
    }
  }
  return setup;
}

// every path below root, with the bytes of each file
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> entries;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string relative = fs::relative(it->path(), root).string();
    entries[relative] =
        it->is_regular_file() && it->file_size() < (1 << 20) ? read_file(it->path()) : "";
  }
  return entries;
}

struct Outcome {
  Verdict verdict = Verdict::accepted;
  std::string detail;
  double seconds = 0;  // the command's wall time
};

struct Exit {
  bool timed_out = false;
  bool survivors = false;
  int status = 0;
};

Exit run_child(const std::vector<std::string>& argv, const fs::path& work, const fs::path& out,
               const fs::path& err, const std::string& path_prefix) {
  std::vector<std::string> environment;
  for (char** e = environ; *e; ++e)
    environment.push_back(std::string(*e).rfind("PATH=", 0) == 0 ? "PATH=" + path_prefix + (*e + 5)
                                                                 : std::string(*e));
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, work.c_str());
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, args[0], &actions, &attributes, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  Exit exit;
  if (error != 0) {
    exit.status = -1;
    return exit;
  }
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<long>(kTimeoutSeconds * 1000));
  while (waitpid(pid, &exit.status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      exit.timed_out = true;
      kill(-pid, SIGKILL);
      waitpid(pid, &exit.status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // a child of the command still running in its process group was orphaned
  exit.survivors = kill(-pid, 0) == 0;
  kill(-pid, SIGKILL);
  return exit;
}

Outcome run_row(const Row& row, const fs::path& root) {
  const fs::path work = root / "work";
  fs::create_directories(work);
  const Setup setup = set_up(row, work);
  const std::string& stdout_target = setup.stdout_path;
  const std::map<std::string, std::string> before = snapshot(root);
  const fs::path out = stdout_target.empty() ? root / "stdout.txt" : fs::path(stdout_target);
  const fs::path err = root / "stderr.txt";
  const Exit exit = run_child(arguments(row.args, work), work, out, err, setup.path_prefix);
  const std::string stderr_text = read_file(err);
  const std::string stdout_text = stdout_target.empty() ? read_file(out) : "";
  fs::remove(err);
  if (stdout_target.empty()) fs::remove(out);
  const std::string shown = stderr_text.substr(0, 300);
  if (exit.timed_out) return {Verdict::hang, "no exit within the timeout"};
  if (exit.status == -1) return {Verdict::crash, "cannot start"};
  if (WIFSIGNALED(exit.status))
    return {Verdict::crash,
            "killed by signal " + std::to_string(WTERMSIG(exit.status)) + ": " + shown};
  const int code = WEXITSTATUS(exit.status);
  if (stderr_text.find("terminate called") != std::string::npos)
    return {Verdict::crash, "uncaught exception: " + shown};
  if (code != row.exit_code)
    return {Verdict::wrong, "exit " + std::to_string(code) + ", expected " +
                                std::to_string(row.exit_code) + ": " + shown};
  const std::string& checked = row.fragment_on_stdout ? stdout_text : stderr_text;
  if (checked.find(row.fragment) == std::string::npos)
    return {Verdict::unclear, "no '" + row.fragment + "' in " +
                                  (row.fragment_on_stdout ? stdout_text.substr(0, 300) : shown)};
  const long lines = std::count(stderr_text.begin(), stderr_text.end(), '\n');
  const bool one_line_expected = !row.fragment_on_stdout && (code != 0 || !row.fragment.empty());
  const bool stderr_ok =
      one_line_expected ? lines == 1 && stderr_text.back() == '\n' : stderr_text.empty();
  if (!stderr_ok) return {Verdict::unclear, "stderr is not as expected: " + shown};
  if (exit.survivors) return {Verdict::left_files, "a child process outlived the command"};
  if (stderr_text.size() > 400) return {Verdict::unclear, "stderr is too long: " + shown};

  // nothing new outside what the row may leave, no temporaries, a failure changes nothing
  const std::map<std::string, std::string> after = snapshot(root);
  for (const auto& [path, bytes] : after) {
    if (path.find(".partial") != std::string::npos) return {Verdict::left_files, "left " + path};
    const bool allowed = std::any_of(row.leaves.begin(), row.leaves.end(), [&](const auto& leave) {
      const std::string prefix = "work/" + expand(leave, work);
      return path == prefix || path.rfind(prefix + "/", 0) == 0;
    });
    const auto old = before.find(path);
    if (old == before.end() && !allowed) return {Verdict::left_files, "left " + path};
    if (old != before.end() && old->second != bytes && code != 0 && code != 3)
      return {Verdict::left_files, "changed " + path + " although it failed"};
  }
  for (const auto& [path, bytes] : before)
    if (!after.count(path) && code != 0)
      return {Verdict::left_files, "removed " + path + " although it failed"};
  for (const std::string& leave : row.leaves)
    if (!fs::exists(work / expand(leave, work))) return {Verdict::wrong, "did not write " + leave};
  return {code == 0 ? Verdict::accepted : Verdict::clear_error, ""};
}

TEST(HostileCatalogue, EveryRowFailsCleanlyOrSucceedsAsExpected) {
  const std::vector<Row> rows = load_catalogue();
  ASSERT_GE(rows.size(), 300u);
  fixtures();
  const fs::path base =
      fs::temp_directory_path() / ("sliderlab_hostile_" + std::to_string(getpid()));
  fs::remove_all(base);
  std::vector<Outcome> outcomes(rows.size());
  std::atomic<size_t> next{0};
  std::vector<std::thread> workers;
  // most rows wait on process start-up more than they compute
  for (int i = 0; i < 8; ++i)
    workers.emplace_back([&] {
      for (size_t r = next++; r < rows.size(); r = next++) {
        const fs::path root = base / ("row_" + std::to_string(r));
        const Clock::time_point start = Clock::now();
        try {
          outcomes[r] = run_row(rows[r], root);
        } catch (const std::exception& e) {
          outcomes[r] = {Verdict::wrong, std::string("the row's setup failed: ") + e.what()};
        }
        outcomes[r].seconds = std::chrono::duration<double>(Clock::now() - start).count();
        std::error_code ignored;
        fs::remove_all(root, ignored);
      }
    });
  for (std::thread& worker : workers) worker.join();
  fs::remove_all(base);
  fs::remove_all(fixtures().root);

  std::map<Verdict, int> counts;
  std::set<std::string> ids;
  for (size_t r = 0; r < rows.size(); ++r) {
    ++counts[outcomes[r].verdict];
    EXPECT_TRUE(ids.insert(rows[r].id).second) << "duplicate id " << rows[r].id;
    const bool good =
        outcomes[r].verdict == Verdict::accepted || outcomes[r].verdict == Verdict::clear_error;
    EXPECT_TRUE(good) << "catalogue.tsv:" << rows[r].line << " " << rows[r].id << ": "
                      << verdict_name(outcomes[r].verdict) << ": " << outcomes[r].detail;
  }
  std::vector<size_t> slowest(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) slowest[r] = r;
  std::sort(slowest.begin(), slowest.end(),
            [&](size_t a, size_t b) { return outcomes[a].seconds > outcomes[b].seconds; });
  for (size_t i = 0; i < std::min<size_t>(5, rows.size()); ++i)
    std::printf("slow: %s %.2f s\n", rows[slowest[i]].id.c_str(), outcomes[slowest[i]].seconds);
  std::printf("hostile catalogue: %zu tried", rows.size());
  for (Verdict v : {Verdict::clear_error, Verdict::accepted, Verdict::crash, Verdict::hang,
                    Verdict::wrong, Verdict::unclear, Verdict::left_files})
    std::printf(", %d %s", counts[v], verdict_name(v));
  std::printf("\n");
}

}  // namespace
}  // namespace sliderlab
