#include "cli/output_option.h"

#include <ostream>

namespace mien::cli {

OutputOptions read_output_options(const Arguments& args) {
    OutputOptions options;
    options.no_clobber = args.has(kNoClobberOption.name);
    return options;
}

bool write_output(VerbContext& context, const std::string& path, const OutputOptions& options,
                  const std::function<void(std::ostream&)>& write) {
    if (path == "-") {
        write(context.out);
        if (!context.out.flush()) {
            context.report() << "cannot write to standard output\n";
            return false;
        }
        return true;
    }
    std::string error;
    auto file = OutputFile::create(path, options, error);
    if (!file) {
        context.report() << error << '\n';
        return false;
    }
    write(file->stream());
    if (auto failure = file->commit()) {
        context.report() << *failure << '\n';
        return false;
    }
    return true;
}

}  // namespace mien::cli
