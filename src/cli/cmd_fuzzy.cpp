// `sgfpt fuzzy export MODEL.json --format fll|fis [--function sin|cos] [--out PATH]`: the
// built-in approximators μs, μc (docs/model.md §5.1) as fuzzylite FLL or MATLAB FIS files. MODEL.json is
// a whole descriptor or a /controller/model object. With --function, that one system goes to
// --out FILE (or stdout); without, both go to --out DIR as mu_s.EXT and mu_c.EXT.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cmd_fuzzy_eval.hpp"
#include "command.hpp"
#include <sgfpt/fuzzy_io/fuzzy_export.hpp>
#include <sgfpt/io/model_files.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/run_writer.hpp>

namespace sgfpt::cli {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string model, format, function, out;
};

double sine(double x) { return std::sin(x); }
double cosine(double x) { return std::cos(x); }

int export_fuzzy(const ExportOptions& o) {
  const ModelConfig m = io::load_model_file(o.model);
  const fuzzy_io::FuzzyFormat format = o.format == "fll" ? fuzzy_io::FuzzyFormat::fll : fuzzy_io::FuzzyFormat::fis;
  const std::string ext = o.format;
  struct Slot {
    std::string key, name;
    const FuzzyPartition* p;
    double (*f)(double);
  };
  const Slot slots[] = {{"sin", "mu_s", &m.fuzzy_sin, sine}, {"cos", "mu_c", &m.fuzzy_cos, cosine}};
  if (o.function.empty() && o.out.empty()) {
    fmt::print(stderr, "error: give --function sin|cos, or --out DIR for both\n");
    return kExitBadInput;
  }
  for (const Slot& s : slots) {
    if (!o.function.empty() && o.function != s.key) continue;
    if (s.p->system) {
      fmt::print(stderr, "error: /controller/model/fuzzy/{} is read from a file; only built-in "
                         "partitions are exported\n", s.key);
      return kExitBadInput;
    }
    if (!fuzzy_io::exportable(*s.p)) {
      fmt::print(stderr, "error: /controller/model/fuzzy/{} uses membership '{}', which FLL and "
                         "FIS cannot express; only triangle and gaussian partitions are "
                         "exported\n", s.key, s.p->membership.kind);
      return kExitBadInput;
    }
  }
  fs::path out;
  if (!o.function.empty() && !o.out.empty()) {
    out = io::real_output_path(o.out);
    std::error_code ec;
    if (fs::exists(fs::symlink_status(out, ec)))  // never overwrites a file it did not make
      throw io::OutputRefused(fmt::format("{} exists; give a new file name", o.out));
  } else if (!o.out.empty()) {
    out = io::prepare_file_directory(o.out, io::OutputKind::fuzzy_export);
  }
  for (const Slot& s : slots) {
    if (!o.function.empty() && o.function != s.key) continue;
    const std::string text = fuzzy_io::export_fuzzy(
        *s.p, s.f, format, s.name,
        fmt::format("{} of {}: the built-in approximator of {}(x) (sgfpt, docs/model.md §5.1)", s.name,
                    fs::path(o.model).filename().string(), s.key));
    if (!o.function.empty()) {
      if (o.out.empty()) {
        std::cout << text;
      } else {
        io::write_file_atomically(out, text);
      }
      return kExitOk;
    }
    io::write_file_atomically(out / (s.name + "." + ext), text);
  }
  return kExitOk;
}

const Registrar fuzzy_command{{.order = 60,
                              .name = "fuzzy",
                              .description = "fuzzy approximators: export the built-in ones as FLL / FIS files, evaluate a file",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<ExportOptions>();
  auto e = std::make_shared<FuzzyEvalOptions>();
  sub.require_subcommand(1);
  CLI::App* exp = sub.add_subcommand("export", "write mu_s / mu_c of MODEL.json (a descriptor or a /controller/model object) as fuzzylite FLL or MATLAB FIS");
  exp->add_option("model", o->model, "descriptor or model object (JSON)")->required();
  exp->add_option("--format", o->format, "fll or fis")->required()->check(CLI::IsMember({"fll", "fis"}));
  exp->add_option("--function", o->function, "only mu_s (sin) or mu_c (cos)")->check(CLI::IsMember({"sin", "cos"}));
  exp->add_option("--out,-o", o->out, "with --function: a new file (default stdout); without: the directory for mu_s.EXT, mu_c.EXT (new, or one this command made)");
  CLI::App* ev = add_fuzzy_eval(sub, *e);
  return [o, e, ev] { return ev->parsed() ? run_fuzzy_eval(*e) : export_fuzzy(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
