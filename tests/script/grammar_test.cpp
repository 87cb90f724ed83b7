#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "script/parse_script.h"
#include "support/file_text.h"

namespace mien {
namespace {

// PEGTL's analysis finds rules that could repeat without consuming input (endless loops) and
// left recursion. The grammar lives in one translation unit, so the analysis runs there.
TEST(ScriptGrammar, AnalysisFindsNoProblems) {
    EXPECT_EQ(analyze_script_grammar(true), 0u);
}

// Every rule of the header is preceded by its EBNF line (continued on lines that start with
// "//" and more blanks); grammar/README.md must show each of them as it is.
TEST(ScriptGrammar, EveryRuleHasItsEbnfLineAndTheReadmeHasThemAll) {
    const std::string header = file_text(MIEN_SOURCE_DIR "/grammar/mien_grammar.hpp");
    const std::string readme = file_text(MIEN_SOURCE_DIR "/grammar/README.md");
    ASSERT_FALSE(header.empty());
    std::istringstream lines(header);
    std::string line, ebnf, previous;
    int rules = 0;
    const std::regex rule_line("^// ([a-z_0-9]+) = .*$");
    const std::regex struct_line("^struct ([a-z_0-9]+)( .*)?$");
    std::smatch m;
    std::string last_ebnf_name;
    const auto flush = [&] {
        if (!ebnf.empty()) {
            EXPECT_NE(readme.find(ebnf), std::string::npos) << "not in grammar/README.md:\n"
                                                            << ebnf;
        }
        ebnf.clear();
    };
    while (std::getline(lines, line)) {
        if (std::regex_match(line, m, rule_line)) {
            flush();
            ebnf = line.substr(3);
            last_ebnf_name = m[1];
        } else if (!ebnf.empty() && line.rfind("//   ", 0) == 0) {
            ebnf += "\n" + line.substr(3);
        } else if (std::regex_match(line, m, struct_line) && m[1] != "recoverable_error") {
            EXPECT_EQ(m[1], last_ebnf_name)
                << "struct " << m[1] << " is not preceded by its EBNF line";
            flush();
            ++rules;
        }
    }
    EXPECT_GE(rules, 50);
}

}  // namespace
}  // namespace mien
