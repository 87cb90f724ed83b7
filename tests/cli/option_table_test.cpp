#include "cli/option_table.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "cli/verb.h"
#include "support/verb_run.h"

namespace mien::cli {
namespace {

// The verbs that make a performance from a script.
constexpr const char* kPerformingVerbs[] = {"tracks", "convert", "export",
                                            "speak",  "play",    "render"};

TEST(OptionTable, EveryOptionAVerbNamesIsInTheTable) {
    for (const Verb& verb : verbs()) {
        if (!verb.options)
            continue;
        for (std::string_view name : verb.options->options)
            EXPECT_NE(find_option(verb.name, name), nullptr) << verb.name << " " << name;
        for (const UsageForm& form : verb.options->forms) {
            for (std::string_view name : form.options)
                EXPECT_NE(find_option(verb.name, name), nullptr) << verb.name << " " << name;
        }
    }
}

TEST(OptionTable, EachOptionIsWrittenOnceAndUsed) {
    std::set<std::pair<std::string_view, std::string_view>> rows;
    for (const Option& option : option_table()) {
        EXPECT_TRUE(rows.insert({option.verb, option.name}).second)
            << option.verb << " " << option.name << " twice";
        EXPECT_FALSE(option.help.empty()) << option.name;
        bool used = false;
        for (const Verb& verb : verbs()) {
            // A verb's own options, or each of its sub-commands' ("rig fit").
            std::vector<const VerbOptions*> forms(verb.sub_commands.begin(),
                                                  verb.sub_commands.end());
            if (verb.options)
                forms.push_back(verb.options);
            for (const VerbOptions* form : forms) {
                if (!option.verb.empty() && option.verb != form->verb)
                    continue;
                for (std::string_view name : form->options)
                    used =
                        used || (name == option.name && find_option(form->verb, name) == &option);
            }
        }
        EXPECT_TRUE(used) << option.verb << " " << option.name << " is taken by no verb";
    }
}

// A user can render what they plotted: every verb that makes a performance reads every
// performance option, and reads it the same way.
TEST(OptionTable, EveryPerformingVerbTakesEveryPerformanceOption) {
    for (const char* verb_name : kPerformingVerbs) {
        const Verb* verb = find_verb(verb_name);
        ASSERT_NE(verb, nullptr) << verb_name;
        ASSERT_NE(verb->options, nullptr) << verb_name;
        const std::vector<OptionSpec> specs = option_specs(*verb->options);
        for (std::string_view name : options_of(OptionGroup::performance)) {
            bool taken = false;
            for (const OptionSpec& spec : specs)
                taken = taken || spec.name == name;
            EXPECT_TRUE(taken) << verb_name << " does not take " << name;
        }
        // Read, not only accepted: a bad value is refused with the same words.
        // convert needs its output named before it reads anything else.
        auto with = [&](std::vector<std::string> options) {
            std::vector<std::string> args = {verb_name, "script.mien", "-o", "out.anim"};
            if (std::string_view(verb_name) != "convert")
                args.resize(2);
            args.insert(args.end(), options.begin(), options.end());
            return run(args);
        };
        const VerbRun seed = with({"--seed", "seven"});
        EXPECT_EQ(seed.code, kExitUsage) << verb_name << ": " << seed.err;
        EXPECT_NE(seed.err.find(std::string("mien ") + verb_name +
                                ": --seed: the seed is a whole number, not 'seven'"),
                  std::string::npos)
            << verb_name << ": " << seed.err;
        const VerbRun idle = with({"--idle", "sometimes"});
        EXPECT_EQ(idle.code, kExitUsage) << verb_name << ": " << idle.err;
        EXPECT_NE(idle.err.find("--idle: idle is 'on' or 'off'"), std::string::npos)
            << verb_name << ": " << idle.err;
    }
}

TEST(OptionTable, HelpKeepsItsOptionLinesWithinEightyColumns) {
    for (const Verb& verb : verbs()) {
        if (!verb.options)
            continue;
        const std::string help = verb_help(*verb.options);
        std::istringstream lines(help);
        for (std::string line; std::getline(lines, line);) {
            if (line.rfind("  ", 0) == 0 || line.rfind("usage:", 0) == 0) {
                EXPECT_LE(line.size(), 79u) << verb.name << ": " << line;
            }
        }
    }
}

TEST(OptionTable, TheUsageLineShowsWhatTheVerbNeeds) {
    const std::string help = run({"help", "convert"}).out;
    EXPECT_EQ(help.rfind("usage: mien convert FILE -o OUT [--lexicon DIR]", 0), 0u) << help;
    EXPECT_NE(help.find("[--allow-path DIR]..."), std::string::npos) << help;
    const std::string speak = run({"help", "speak"}).out;
    EXPECT_NE(speak.find("\n       mien speak --voices\n"), std::string::npos) << speak;
}

}  // namespace
}  // namespace mien::cli
