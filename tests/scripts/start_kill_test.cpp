// start.sh and kill.sh: option parsing (dry run), and kill.sh stopping exactly the processes
// start.sh started for one port while another "match" keeps running.
#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace parallax {
namespace {

const std::string kSource = PARALLAX_SOURCE_DIR;
const std::string kBin = PARALLAX_BINARY_DIR;

struct ShellResult {
  int code;
  std::string out;
};

ShellResult sh(const std::string& cmd) {
  ShellResult r{0, ""};
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

ShellResult dry(const std::string& args) {
  return sh("PARALLAX_DRY_RUN=1 " + kSource + "/start.sh " + args);
}

TEST(StartScript, DefaultsAndHeliosStyleOptions) {
  auto r = dry("");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("host=localhost port=6000 coach_port=6002 team=Parallax number=11 unum=0 "
                       "coach=true"),
            std::string::npos)
      << r.out;
  r = dry("-h 10.0.0.5 -p 7000 -t Other -n 5 -C -f " + kSource + "/formations");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("host=10.0.0.5 port=7000 coach_port=7002 team=Other number=5 unum=0 "
                       "coach=false"),
            std::string::npos)
      << r.out;
  r = dry("--host h --port 7100 --coach-port 7300 --teamname T2 --unum 4 --without-coach "
          "--record /tmp/x --version 19 --estimator baseline");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("host=h port=7100 coach_port=7300 team=T2 number=11 unum=4 coach=false"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("record=/tmp/x version=19 estimator=baseline"), std::string::npos);
}

TEST(StartScript, RejectsBadOptions) {
  EXPECT_NE(dry("--bogus").code, 0);
  EXPECT_NE(dry("-p").code, 0);
  EXPECT_NE(dry("-p abc").code, 0);
  EXPECT_NE(dry("-n 12").code, 0);
  EXPECT_NE(dry("-f /nonexistent").code, 0);
  const ShellResult help = sh(kSource + "/start.sh --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--without-coach"), std::string::npos);
  EXPECT_NE(help.out.find("TEAMDIR NUM"), std::string::npos);
}

// Running and not a zombie (orphans may stay unreaped where init does not reap them).
bool alive(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_field, name, state;
  if (!(stat >> pid_field >> name >> state)) return false;
  return state != "Z";
}

std::vector<int> read_pids(const std::string& file) {
  std::vector<int> pids;
  std::ifstream in(file);
  int p;
  while (in >> p) pids.push_back(p);
  return pids;
}

TEST(KillScript, StopsOnlyTheProcessesOfItsPort) {
  if (!std::filesystem::exists(kBin + "/parallax_player")) GTEST_SKIP() << "player not built";
  const std::string run_dir = testing::TempDir() + "parallax-run-test";
  std::filesystem::remove_all(run_dir);
  const std::string env = "PARALLAX_RUN_DIR=" + run_dir + " PARALLAX_BIN_DIR=" + kBin + " ";
  // Two "matches" on ports where no server listens: the players keep retrying init.
  for (const char* port : {"39001", "39011"}) {
    const ShellResult r = sh(env + kSource + "/start.sh -p " + port + " -n 2 -C --log-dir " + run_dir);
    ASSERT_EQ(r.code, 0) << r.out;
  }
  const auto a = read_pids(run_dir + "/port-39001.pids");
  const auto b = read_pids(run_dir + "/port-39011.pids");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (int p : a) EXPECT_TRUE(alive(p));
  const ShellResult k = sh(env + kSource + "/kill.sh -p 39001");
  EXPECT_EQ(k.code, 0) << k.out;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (int p : a) EXPECT_FALSE(alive(p)) << "pid " << p << " of port 39001 survived";
  for (int p : b) EXPECT_TRUE(alive(p)) << "pid " << p << " of port 39011 was killed";
  EXPECT_EQ(sh(env + kSource + "/kill.sh --port 39011").code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (int p : b) EXPECT_FALSE(alive(p));
  EXPECT_NE(sh(env + kSource + "/kill.sh -p notaport").code, 0);
  EXPECT_EQ(sh(env + kSource + "/kill.sh -p 39021").code, 0);  // nothing started there: a no-op
}

}  // namespace
}  // namespace parallax

namespace parallax {
namespace {

// A bad formation file stops the player and the coach before they connect, naming the file.
TEST(FormationFiles, ABadFileStopsThePlayerAndTheCoachNamingIt) {
  if (!std::filesystem::exists(kBin + "/parallax_player")) GTEST_SKIP() << "player not built";
  const auto dir = std::filesystem::temp_directory_path() / "parallax_bad_formations";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/formations"))
    std::filesystem::copy_file(e.path(), dir / e.path().filename());
  std::ofstream(dir / "setplay-our.conf") << "{ \"method\" : \"DelaunayTriangulation\", \"role\" : [] }";
  for (const char* prog : {"parallax_player", "parallax_coach"}) {
    const auto r = sh(kBin + "/" + prog + " --port 1 --server-timeout 1 --formation " + dir.string());
    EXPECT_EQ(r.code, 2) << prog << ": " << r.out;
    EXPECT_NE(r.out.find("setplay-our.conf"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no role for player 1"), std::string::npos) << r.out;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace parallax
