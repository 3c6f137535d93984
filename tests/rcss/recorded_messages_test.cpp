// Every line the server sent in the recorded matches must parse into a known kind, cleanly.
#include <gtest/gtest.h>

#include <map>

#include "rcss/parser.h"
#include "replay/gz_line_reader.h"
#include "support/shared_data.h"

namespace parallax::rcss {

TEST(RecordedMessages, EveryLineOfEveryOclFileParsesWithoutWarning) {
  const auto files = test::all_ocl_files();
  if (files.empty()) GTEST_SKIP() << "no recorded matches under " << test::shared_data_dir();
  std::size_t lines = 0;
  std::map<std::string, std::size_t> kinds;
  for (const auto& path : files) {
    const bool coach = path.filename().string().find("coach") != std::string::npos;
    replay::GzLineReader in(path.string());
    ASSERT_TRUE(in.is_open()) << path;
    std::string line;
    std::size_t failures = 0;
    while (in.next(line)) {
      ++lines;
      const ParseResult r = parse_message(line, coach ? Receiver::kCoach : Receiver::kPlayer);
      if (!r.ok()) {
        ADD_FAILURE() << path.filename() << ": " << r.warning;
        if (++failures > 5) break;
        continue;
      }
      ++kinds[kind_name(*r.message)];
    }
    ASSERT_EQ(failures, 0u) << path;
  }
  EXPECT_GT(lines, 1000000u);  // two full matches, 24 logs each
  EXPECT_GT(kinds["see"], 100000u);
  EXPECT_GT(kinds["sense_body"], 100000u);
  EXPECT_GT(kinds["hear"], 100000u);
  EXPECT_GT(kinds["see_global"], 10000u);
  EXPECT_EQ(kinds["server_param"], files.size());
}

}  // namespace parallax::rcss
