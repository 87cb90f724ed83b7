// docs/language.md is the reference of the language; its ```mien examples must check clean
// against the real dictionary, and an example that names its source (a first line
// `# from scripts/NAME.mien`) must be a verbatim part of that script.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "script/check_script.h"
#include "support/file_text.h"

namespace mien {
namespace {

namespace fs = std::filesystem;

struct Block {
    int line;  // of the opening fence
    std::string text;
};

std::vector<Block> mien_blocks(const std::string& markdown) {
    std::vector<Block> blocks;
    std::istringstream lines(markdown);
    std::string line;
    int number = 0;
    Block* open = nullptr;
    while (std::getline(lines, line)) {
        ++number;
        if (open) {
            if (line.rfind("```", 0) == 0) {
                open = nullptr;
            } else {
                open->text += line + "\n";
            }
        } else if (line == "```mien") {
            blocks.push_back({number, {}});
            open = &blocks.back();
        }
    }
    return blocks;
}

TEST(LanguageReference, EveryMienExampleChecksClean) {
    const fs::path root(MIEN_SOURCE_DIR);
    const std::vector<Block> blocks = mien_blocks(file_text(root / "docs" / "language.md"));
    ASSERT_GE(blocks.size(), 10u);
    const LexiconLoad load = load_lexicon_directory((root / "lexicon").string());
    ASSERT_FALSE(has_errors(load.diagnostics));
    for (const Block& block : blocks) {
        const std::string name = "docs/language.md:" + std::to_string(block.line);
        SCOPED_TRACE(name);
        const ScriptParse parse = parse_script(make_source(name, block.text));
        CheckOptions options;
        options.directives.base_directory = (root / "scripts").string();
        // The recorded-voice example reaches from scripts/ into tests/, as a script run with
        // `--allow-path tests` may (the path policy).
        options.directives.allowed_paths = {(root / "tests").string()};
        const CheckedScript checked = check_script(parse.script, load.lexicon, options);
        EXPECT_EQ(format_diagnostics(script_diagnostics(parse, checked)), "");

        const std::string from = "# from scripts/";
        if (block.text.rfind(from, 0) == 0) {
            const std::size_t end = block.text.find('\n');
            const std::string script = block.text.substr(from.size(), end - from.size());
            const std::string body = block.text.substr(end + 1);
            EXPECT_NE(file_text(root / "scripts" / script).find(body), std::string::npos)
                << "the example is not a verbatim part of scripts/" << script;
        }
    }
}

}  // namespace
}  // namespace mien
