#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "temp_dir.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/output_plan.hpp"
#include "wavedir/io/report.hpp"

namespace fs = std::filesystem;
using wavedir::ConfigError;
using wavedir::io::AtomicFile;
using wavedir::io::OutputPlan;
using wavedir::io::OutputTransaction;
using wavedir::test::file_exists;
using wavedir::test::read_text;
using wavedir::test::TempDir;

namespace {

// The message of the ConfigError that check() throws ("" when it throws none).
std::string refusal(const OutputPlan& plan) {
  try {
    plan.check();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A process id that is certainly not alive: a child that exited and was reaped.
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

}  // namespace

TEST_CASE("an output that is an input is refused by file identity, naming both options and the path", "[io][outputs]") {
  TempDir dir;
  const auto in = dir.write("in.csv", "time\n0\n");
  OutputPlan plan;
  plan.input("--input", in);
  plan.output_file("--report", in);
  CHECK(refusal(plan) == "--report " + in + " is the same file as --input " + in + "; inputs are never modified");

  // "./", "..", a symbolic link and a hard link all name the same file.
  const std::string dotted = dir.path() + "/./sub/../in.csv";
  fs::create_directory(dir.file("sub"));
  fs::create_symlink(in, dir.file("link.csv"));
  fs::create_hard_link(in, dir.file("hard.csv"));
  for (const auto& alias : {dotted, dir.file("link.csv"), dir.file("hard.csv")}) {
    OutputPlan p;
    p.input("--input", in);
    p.output_file("--out", alias);
    CHECK_THAT(refusal(p), Catch::StartsWith("--out " + alias + " is the same file as --input " + in));
  }
  // A different file is fine.
  OutputPlan ok;
  ok.input("--input", in);
  ok.output_file("--out", dir.file("out.csv"));
  CHECK(refusal(ok).empty());
}

TEST_CASE("an output folder holding an input, an output inside an input folder and two equal outputs are refused",
          "[io][outputs]") {
  TempDir dir;
  const auto in = dir.write("w/seg.csv", "time\n0\n");
  OutputPlan holds;
  holds.input("--input", in);
  holds.output_folder("--out", dir.path() + "/w/");
  CHECK(refusal(holds) == "--out " + dir.path() + "/w/ is a folder that holds --input " + in + "; inputs are never modified");

  const auto logs = dir.write("logs/imuData.txt", "x\n");
  OutputPlan inside;
  inside.input("--data", dir.file("logs"));
  inside.output_file("--out", dir.file("logs/eval.json"));
  CHECK_THAT(refusal(inside), Catch::Contains("is inside the folder --data " + dir.file("logs")));

  // Two outputs that do not exist yet compare by their weakly canonical paths.
  OutputPlan twice;
  twice.output_file("--out", dir.file("a.csv"));
  twice.output_file("--report", dir.path() + "/./a.csv");
  CHECK(refusal(twice) == "--report " + dir.path() + "/./a.csv is the same file as --out " + dir.file("a.csv") +
                              "; every output needs its own path");
  // "" (an option not given) and "-" (standard input) are no paths.
  OutputPlan none;
  none.input("--input", "-");
  none.input("--format", "");
  none.output_file("--report", "");
  CHECK(refusal(none).empty());
}

TEST_CASE("output places are checked before any work: a missing folder, a folder given as a file name",
          "[io][outputs]") {
  TempDir dir;
  OutputPlan missing;
  missing.output_file("--report", dir.file("nodir/r.json"));
  CHECK(refusal(missing) == "--report " + dir.file("nodir/r.json") + ": the folder " + dir.file("nodir") + " does not exist");
  OutputPlan folder;
  folder.output_file("--out", dir.path() + "/sub/");
  CHECK(refusal(folder) == "--out " + dir.path() + "/sub/: is a folder, give a file name");
  fs::create_directory(dir.file("sub"));
  OutputPlan existing;
  existing.output_file("--out", dir.file("sub"));
  CHECK_THAT(refusal(existing), Catch::Contains("is a folder, give a file name"));
  // A file inside an output folder the command creates, and a folder to create below a file.
  OutputPlan created;
  created.output_folder("--out", dir.file("new/deeper"));
  created.output_file("--log", dir.file("new/deeper/log.txt"));
  CHECK(refusal(created).empty());
  const auto file = dir.write("plain.txt", "x");
  OutputPlan below_file;
  below_file.output_folder("--out", file + "/x");
  CHECK_THAT(refusal(below_file), Catch::Contains("is not a folder"));
  CHECK(dir.entries() == std::vector<std::string>{"plain.txt", "sub"});  // check() creates nothing
}

TEST_CASE("a transaction renames every staged output at commit, and none when it is dropped", "[io][outputs]") {
  TempDir dir;
  const auto old_out = dir.write("out.csv", "old");
  OutputPlan plan;
  plan.output_file("--out", old_out);
  plan.output_file("--report", dir.file("r.json"));
  plan.output_folder("--dir", dir.file("d"));
  fs::create_directory(dir.file("d"));
  {
    OutputTransaction tx(plan);
    wavedir::io::write_file_atomic(old_out, "new");
    wavedir::io::write_file_atomic(dir.file("r.json"), "{}");
    wavedir::io::write_file_atomic(dir.file("d/a.txt"), "a");
    // Not an output of the plan: renamed at once.
    wavedir::io::write_file_atomic(dir.file("other.txt"), "o");
    fs::create_directory(dir.file("d/trials"));
    wavedir::io::write_file_atomic(dir.file("d/trials/t.json"), "t");  // below the folder, not in it
    CHECK(tx.staged() == 3);
    CHECK(read_text(old_out) == "old");
    CHECK_FALSE(file_exists(dir.file("r.json")));
    CHECK_FALSE(file_exists(dir.file("d/a.txt")));
    CHECK(read_text(dir.file("other.txt")) == "o");
    CHECK(read_text(dir.file("d/trials/t.json")) == "t");
  }  // dropped: a failed command
  CHECK(read_text(old_out) == "old");
  CHECK(dir.entries() == std::vector<std::string>{"d", "other.txt", "out.csv"});
  CHECK(fs::directory_iterator(dir.file("d"))->path().filename() == "trials");

  OutputTransaction tx(plan);
  wavedir::io::write_file_atomic(old_out, "first");
  wavedir::io::write_file_atomic(old_out, "second");  // written twice: the later one wins
  wavedir::io::write_file_atomic(dir.file("r.json"), "{}");
  CHECK(tx.staged() == 2);
  tx.commit();
  CHECK(read_text(old_out) == "second");
  CHECK(read_text(dir.file("r.json")) == "{}");
  CHECK(dir.entries() == std::vector<std::string>{"d", "other.txt", "out.csv", "r.json"});
  // After commit the transaction covers nothing: a later write is renamed at once.
  wavedir::io::write_file_atomic(dir.file("r.json"), "[]");
  CHECK(read_text(dir.file("r.json")) == "[]");
}

TEST_CASE("publish_now renames one staged output out of its transaction (train's incomplete checkpoint)",
          "[io][outputs]") {
  TempDir dir;
  OutputPlan plan;
  plan.output_file("--out", dir.file("m.safetensors"));
  plan.output_file("--report", dir.file("r.json"));
  {
    OutputTransaction tx(plan);
    wavedir::io::write_file_atomic(dir.file("m.safetensors"), "params");
    wavedir::io::write_file_atomic(dir.file("r.json"), "{}");
    CHECK(OutputTransaction::publish_now(dir.file("m.safetensors")));
    CHECK_FALSE(OutputTransaction::publish_now(dir.file("elsewhere")));
  }
  CHECK(dir.entries() == std::vector<std::string>{"m.safetensors"});
  CHECK(read_text(dir.file("m.safetensors")) == "params");
}

TEST_CASE("stale temporaries of dead processes are removed, live ones and other files are kept", "[io][outputs]") {
  TempDir dir;
  const std::string dead = std::to_string(dead_pid()), live = std::to_string(::getpid());
  dir.write("." "out.csv." + dead + ".0.tmp", "stale");
  dir.write(".out.csv." + live + ".3.tmp", "ours, still writing");
  dir.write(".other.csv." + dead + ".0.tmp", "another output's");
  dir.write(".out.csv.x.0.tmp", "not the pattern");
  dir.write("out.csv." + dead + ".0.tmp", "not hidden: not ours");
  dir.write(".out.csv." + dead + ".0.tmp.keep", "not the pattern");
  CHECK(wavedir::io::remove_stale_temporaries(dir.file("out.csv"), false) == 1);
  std::vector<std::string> kept = {".other.csv." + dead + ".0.tmp", ".out.csv." + live + ".3.tmp",
                                   ".out.csv." + dead + ".0.tmp.keep", ".out.csv.x.0.tmp", "out.csv." + dead + ".0.tmp"};
  std::sort(kept.begin(), kept.end());
  CHECK(dir.entries() == kept);
  // For a folder: every AtomicFile temporary of a dead process directly in it.
  CHECK(wavedir::io::remove_stale_temporaries(dir.path(), true) == 1);
  CHECK_FALSE(file_exists(dir.file(".other.csv." + dead + ".0.tmp")));
  // The sweep's window-set folders.
  fs::create_directories(dir.file("w/.tmp-abc123-" + dead + "/x"));
  fs::create_directories(dir.file("w/.tmp-abc123-" + live));
  fs::create_directories(dir.file("w/abc123"));
  CHECK(wavedir::io::remove_stale_temp_folders(dir.file("w")) == 1);
  CHECK_FALSE(file_exists(dir.file("w/.tmp-abc123-" + dead)));
  CHECK(file_exists(dir.file("w/.tmp-abc123-" + live)));
  CHECK(file_exists(dir.file("w/abc123")));
  CHECK(wavedir::io::process_alive(::getpid()));
  CHECK_FALSE(wavedir::io::process_alive(std::stol(dead)));
}

TEST_CASE("a transaction removes the stale temporaries of its outputs when it opens", "[io][outputs]") {
  TempDir dir;
  const std::string dead = std::to_string(dead_pid());
  dir.write(".out.csv." + dead + ".0.tmp", "stale");
  dir.write("sim/.traj_00.csv." + dead + ".7.tmp", "stale");
  OutputPlan plan;
  plan.output_file("--out", dir.file("out.csv"));
  plan.output_folder("--dir", dir.file("sim"));
  OutputTransaction tx(plan);
  CHECK(dir.entries() == std::vector<std::string>{"sim"});
  CHECK(fs::is_empty(dir.file("sim")));
}

TEST_CASE("a folder is hashed as its files: sorted names and contents", "[io][outputs][sha256]") {
  TempDir dir;
  dir.write("logs/b.txt", "bee");
  dir.write("logs/a.txt", "ay");
  const std::string a = wavedir::sha256_hex("ay"), b = wavedir::sha256_hex("bee");
  // By hand: the lines "<name>\0<sha256>\n" in name order.
  const std::string expected =
      wavedir::sha256_hex(std::string("a.txt") + '\0' + a + "\n" + std::string("b.txt") + '\0' + b + "\n");
  CHECK(wavedir::sha256_folder_hex(dir.file("logs")) == expected);
  wavedir::io::Report report("clean");
  report.add_input(dir.file("logs"), 3);
  CHECK(report.to_json()["inputs"][0]["sha256"] == expected);
  // A renamed file changes the hash even with the same bytes.
  fs::rename(dir.file("logs/b.txt"), dir.file("logs/c.txt"));
  CHECK(wavedir::sha256_folder_hex(dir.file("logs")) != expected);
}
