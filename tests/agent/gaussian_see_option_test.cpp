// --gaussian-see: parsed from the command line and the config file (off by default), and sent as
// (gaussian_see) once the server answered init, by the real parallax_player against a stand-in
// server: again after 10 cycles without the server's (ok gaussian_see) (a lost datagram), at most
// twice, and never once the world model has seen the ok.
#include <gtest/gtest.h>

#include <fstream>

#include "agent/cli_options.h"
#include "faults/fault_support.h"

namespace parallax::agent {
namespace {

TEST(GaussianSeeOption, OffByDefaultOnWhenAskedFromCommandLineOrConfig) {
  auto p = parse_player_options({});
  ASSERT_TRUE(p.player) << p.error;
  EXPECT_FALSE(p.player->gaussian_see);
  EXPECT_TRUE(after_connect_commands(*p.player).empty());

  p = parse_player_options({"--gaussian-see"});
  ASSERT_TRUE(p.player) << p.error;
  EXPECT_TRUE(p.player->gaussian_see);
  const auto cmds = after_connect_commands(*p.player);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].text, "(gaussian_see)");

  p = parse_player_options({"--gaussian-see=false"});
  ASSERT_TRUE(p.player) << p.error;
  EXPECT_FALSE(p.player->gaussian_see);

  const std::string conf = faults::temp_path("player.conf");
  std::ofstream(conf) << "say = false\ngaussian-see = true\n";
  p = parse_player_options({"--config", conf});
  ASSERT_TRUE(p.player) << p.error;
  EXPECT_TRUE(p.player->gaussian_see);
  // The command line wins over the file.
  p = parse_player_options({"--config", conf, "--gaussian-see=false"});
  ASSERT_TRUE(p.player) << p.error;
  EXPECT_FALSE(p.player->gaussian_see);
  std::filesystem::remove(conf);

  // The shipped conf/player.conf names the option (commented out: the default stays off).
  std::ifstream shipped(std::string(PARALLAX_SOURCE_DIR) + "/conf/player.conf");
  std::stringstream text;
  text << shipped.rdbuf();
  EXPECT_NE(text.str().find("# gaussian-see = false"), std::string::npos);
  p = parse_player_options({"--config", std::string(PARALLAX_SOURCE_DIR) + "/conf/player.conf"});
  ASSERT_TRUE(p.player) << p.error;
  EXPECT_FALSE(p.player->gaussian_see);
}

using namespace faults;

// Runs the player against a stand-in server for `cycles` synch cycles and counts the
// (gaussian_see) requests it sends; with `answer`, the server confirms the first one.
int gaussian_requests(const std::vector<std::string>& extra, bool answer, int cycles) {
  if (!std::filesystem::exists(kPlayer)) return -1;
  StandInServer server;
  std::vector<std::string> args{kPlayer, "--host", "127.0.0.1", "--port", std::to_string(server.port()),
                                "--team", "GaussT"};
  args.insert(args.end(), extra.begin(), extra.end());
  LoggedChild player(args, temp_path("player.log"));
  if (server.accept(5000ms, "(init l 2 play_on)").empty()) return -2;
  int requests = 0;
  auto count = [&](const std::vector<std::string>& got) {
    for (const auto& d : got) {
      if (d.find("(gaussian_see)") == std::string::npos) continue;
      if (answer && requests == 0) server.send("(ok gaussian_see)");
      ++requests;
    }
  };
  // The request follows the init reply at once, before any cycle.
  count(server.listen(300ms));
  for (int i = 0; i < cycles; ++i) count(server.cycle().received);
  return requests;
}

TEST(GaussianSeeOption, PlayerSendsTheRequestAfterInitOnlyWhenAsked) {
  if (!std::filesystem::exists(kPlayer)) GTEST_SKIP() << "parallax_player not built";
  EXPECT_EQ(gaussian_requests({}, false, 25), 0);
  EXPECT_EQ(gaussian_requests({"--gaussian-see"}, true, 25), 1);
  // Never confirmed: the first request and two more, 10 cycles apart.
  EXPECT_EQ(gaussian_requests({"--gaussian-see"}, false, 35), 3);
}

}  // namespace
}  // namespace parallax::agent
