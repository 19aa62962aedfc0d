// The front end's in-memory files (FrontEndOptions::files): what a built
// executable compiles its embedded description from.
#include "backend_test_support.h"

namespace chitin::backend::test {
namespace {

TEST(EmbeddedFiles, MainFileAndIncludesComeFromMemoryBeforeTheDisk) {
  const std::string dir = freshDir("embedded");
  // On disk, a part.chitin that would break the description: memory must win.
  std::ofstream(dir + "/part.chitin") << "this is not chitin\n";
  std::map<std::string, std::string> files;
  files[dir + "/main.chitin"] =
      "include \"part.chitin\";\n"
      "ENVIRONMENT world { gravity = (0, 0, -1); }\n";
  files[dir + "/part.chitin"] = "const G = 1;\n";
  FrontEndOptions options;
  options.files = &files;
  SourceManager sources;
  DiagnosticEngine diags(sources);
  auto d = runFrontEnd(dir + "/main.chitin", options, sources, diags);
  std::ostringstream messages;
  diags.render(messages, false);
  ASSERT_TRUE(d != nullptr) << messages.str();
  EXPECT_FALSE(diags.hasErrors()) << messages.str();
  EXPECT_TRUE(d->names.find("world") != nullptr);
  EXPECT_EQ(sources.file(d->main_file).text, files[dir + "/main.chitin"]);
  bool part_from_memory = false;
  for (std::size_t i = 0; i < sources.size(); ++i)
    part_from_memory = part_from_memory || sources.file(static_cast<FileId>(i)).text == "const G = 1;\n";
  EXPECT_TRUE(part_from_memory);
}

TEST(EmbeddedFiles, WithoutTheMapTheDiskIsRead) {
  const std::string dir = freshDir("embedded_disk");
  std::ofstream(dir + "/main.chitin") << "include \"part.chitin\";\n";
  std::ofstream(dir + "/part.chitin") << "this is not chitin\n";
  SourceManager sources;
  DiagnosticEngine diags(sources);
  runFrontEnd(dir + "/main.chitin", FrontEndOptions{}, sources, diags);
  EXPECT_TRUE(diags.hasErrors());
}

}  // namespace
}  // namespace chitin::backend::test
