#include "run_folder/seeding.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "brain/rule_text.hpp"
#include "brain/text_io.hpp"
#include "profile/rule_file.hpp"
#include "run_folder/files.hpp"

namespace run_folder {

namespace fsys = std::filesystem;

std::vector<fsys::path> seed_files(const std::vector<std::string>& paths) {
  std::vector<fsys::path> out;
  for (const std::string& p : paths) {
    const fsys::path path(p);
    if (!fsys::exists(path)) throw std::runtime_error(p + ": no such seed file or folder");
    if (!fsys::is_directory(path)) {
      out.push_back(path);
      continue;
    }
    std::vector<fsys::path> found;
    const bool run_folder = fsys::exists(path / "trials.csv");
    for (const auto& entry : fsys::directory_iterator(path)) {
      const fsys::path best = entry.path() / "best.rules";
      if (run_folder && entry.is_directory() && entry.path().filename().string().rfind("trial-", 0) == 0 &&
          fsys::exists(best))
        found.push_back(best);
      if (!run_folder && entry.path().extension() == ".rules") found.push_back(entry.path());
    }
    if (found.empty()) throw std::runtime_error(p + ": holds no rule sets to seed from");
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

namespace {

// A seed file read with its own profile, its rules checked against the run's skill set.
profile::RuleFile read_seed(const fsys::path& f, const profile::Profile& run) {
  const std::string text = brain::read_text_file(f, "seed rule file", brain::kMaxRuleFileBytes);
  profile::RuleFile file = profile::parse_rule_file(text, f.string(), run);
  if (file.profile.skills != run.skills)
    brain::parse_rules(text, f.string() + " (this run's skill set)", run.skills);
  return file;
}

}  // namespace

std::vector<brain::RuleSet> unique_seeds(const std::vector<fsys::path>& files, const profile::Profile& run,
                                         brain::Environment env, int count,
                                         std::vector<std::string>& warnings) {
  std::vector<brain::RuleSet> out;
  for (const fsys::path& f : files) {
    if (static_cast<int>(out.size()) == count) break;
    profile::RuleFile file = read_seed(f, run);
    if (std::find(out.begin(), out.end(), file.rules) != out.end()) continue;
    out.push_back(std::move(file.rules));
    if (file.profile.membership && *file.profile.membership == brain::default_membership(env))
      file.profile.membership.reset();
    std::string keys;
    for (const std::string& k : profile::differences(file.profile, run))
      keys += (keys.empty() ? "" : ", ") + k + " " + profile::value_of(file.profile, k) +
              " (this run: " + profile::value_of(run, k) + ")";
    if (!keys.empty())
      warnings.push_back(f.string() + ": evolved as another player: " + keys +
                         "; seeded as this run's player");
  }
  return out;
}

std::vector<ga::Chromosome> seed_population(const std::vector<brain::RuleSet>& seeds, int copies) {
  std::vector<ga::Chromosome> out;
  for (const brain::RuleSet& rs : seeds)
    for (int k = 0; k < copies; ++k) out.push_back(ga::encode(rs));
  return out;
}

// Writes the seeds into the run folder (seeds/NN.rules, and seeds.txt naming their sources).
void record_seeds(const fsys::path& dir, const std::vector<fsys::path>& files,
                  const std::vector<brain::RuleSet>& seeds, const profile::Profile& run) {
  if (seeds.empty()) return;
  fsys::create_directories(dir / "seeds");
  std::string list = "# seed, the rule file it was read from (the first file holding that rule set)\n";
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%02zu.rules", i + 1);
    for (const fsys::path& f : files)
      if (read_seed(f, run).rules == seeds[i]) {
        list += std::string(name) + " " + f.string() + "\n";
        break;
      }
    write_atomically(
        dir / "seeds" / name,
        profile::to_text({{"# seed " + std::to_string(i + 1) + " of this run"}, true, run, seeds[i]}));
  }
  write_atomically(dir / "seeds.txt", list);
}

// The seeds a run folder recorded, in order.
std::vector<brain::RuleSet> recorded_seeds(const fsys::path& dir, const profile::Profile& run) {
  if (!fsys::exists(dir / "seeds")) return {};
  std::vector<fsys::path> files;
  for (const auto& entry : fsys::directory_iterator(dir / "seeds"))
    if (entry.path().extension() == ".rules") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<brain::RuleSet> out;
  for (const fsys::path& f : files) out.push_back(read_seed(f, run).rules);
  return out;
}

}  // namespace run_folder
