#include "bench/accuracy/tables.hpp"

#include <algorithm>
#include <cstdio>

namespace curvesmooth::bench {

namespace {

struct Summary {
  double mean = 0, p95 = 0, turning = 0;
  int components_wrong = 0, cases_wrong = 0;
};

Summary summarize(const std::vector<Score>& scores, const std::vector<std::size_t>& which) {
  Summary s;
  for (std::size_t k : which) {
    s.mean += scores[k].mean, s.p95 += scores[k].p95, s.turning += scores[k].turning;
    s.components_wrong += scores[k].components_wrong;
    s.cases_wrong += scores[k].components_wrong > 0;
  }
  const double n = std::max<double>(1.0, static_cast<double>(which.size()));
  s.mean /= n, s.p95 /= n, s.turning /= n;
  return s;
}

const std::vector<Score>& primary(const Run& run) { return run.select_on_curve ? run.curve : run.mask; }

template <class Keep>
std::vector<std::size_t> cases_where(const std::vector<Case>& cases, Keep keep) {
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < cases.size(); ++k)
    if (keep(cases[k])) which.push_back(k);
  return which;
}

// One output of a run: its mask, or its own curve.
struct Row {
  const Run* run;
  bool curve;
  std::string label() const {
    return run->family + ", " + (curve ? run->curve_name : run->curve_name.empty() ? "mask" : "its mask");
  }
  const std::vector<Score>& scores() const { return curve ? run->curve : run->mask; }
};

}  // namespace

void print_tables(const std::vector<Case>& cases, const std::vector<Run>& runs, const std::vector<NoiseLevel>& levels,
                  const std::vector<std::string>& noises, int size) {
  std::vector<std::string> families;
  for (const Run& run : runs)
    if (std::find(families.begin(), families.end(), run.family) == families.end()) families.push_back(run.family);

  for (const NoiseLevel& level : levels) {
    const auto at_level = cases_where(cases, [&](const Case& c) { return c.level.factor == level.factor; });
    if (at_level.empty()) continue;
    const auto thin = cases_where(cases, [&](const Case& c) { return c.level.factor == level.factor && c.thin; });
    const auto specks = cases_where(cases, [&](const Case& c) {
      return c.level.factor == level.factor && (c.noise == "specks" || c.noise == "mix");
    });
    // Each family at its best single setting for this level.
    std::vector<Row> rows;
    for (const std::string& family : families) {
      const Run* best = nullptr;
      for (const Run& run : runs)
        if (run.family == family &&
            (!best || summarize(primary(run), at_level).mean < summarize(primary(*best), at_level).mean))
          best = &run;
      if (!best->curve_name.empty()) rows.push_back({best, true});
      rows.push_back({best, false});
    }
    std::printf("\n## Noise %s: %zu cases (%d px), each method at its best single setting for this level\n\n",
                level.name().c_str(), at_level.size(), size);
    std::printf("Columns: mean / p95 distance px and turning / clean over all cases; components wrong (cases); "
                "thin-part shapes (%zu cases) mean / p95; specks and mix cases (%zu) mean / components wrong.\n\n",
                thin.size(), specks.size());
    std::printf("| method | setting | mean | p95 | turning | wrong (cases) | thin mean / p95 | specks mean / wrong |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& row : rows) {
      const Summary s = summarize(row.scores(), at_level), t = summarize(row.scores(), thin),
                    p = summarize(row.scores(), specks);
      char thin_text[32] = "-", specks_text[32] = "-";  // "-" when the level has no such case
      if (!thin.empty()) std::snprintf(thin_text, sizeof thin_text, "%.2f / %.2f", t.mean, t.p95);
      if (!specks.empty()) std::snprintf(specks_text, sizeof specks_text, "%.2f / %d", p.mean, p.components_wrong);
      std::printf("| %s | %s | %.2f | %.2f | %.2f | %d (%d) | %s | %s |\n", row.label().c_str(),
                  row.run->setting.c_str(), s.mean, s.p95, s.turning, s.components_wrong, s.cases_wrong, thin_text,
                  specks_text);
    }
    std::printf("\nPer noise model at %s, mean / p95 px:\n\n| method |", level.name().c_str());
    for (const std::string& n : noises) std::printf(" %s |", n.c_str());
    std::printf("\n|---|");
    for (std::size_t n = 0; n < noises.size(); ++n) std::printf("---:|");
    std::printf("\n");
    for (const Row& row : rows) {
      std::printf("| %s |", row.label().c_str());
      for (const std::string& n : noises) {
        const Summary s = summarize(row.scores(), cases_where(cases, [&](const Case& c) {
                                      return c.level.factor == level.factor && c.noise == n;
                                    }));
        std::printf(" %.2f / %.2f |", s.mean, s.p95);
      }
      std::printf("\n");
    }
    std::vector<std::string> thin_shapes;
    for (std::size_t k : thin)
      if (std::find(thin_shapes.begin(), thin_shapes.end(), cases[k].shape) == thin_shapes.end())
        thin_shapes.push_back(cases[k].shape);
    if (!thin_shapes.empty()) {
      std::printf("\nThin-part shapes at %s, p95 px (mean over the noise models), same settings as above:\n\n| method |",
                  level.name().c_str());
      for (const std::string& shape : thin_shapes) std::printf(" %s |", shape.c_str());
      std::printf("\n|---|");
      for (std::size_t n = 0; n < thin_shapes.size(); ++n) std::printf("---:|");
      std::printf("\n");
      for (const Row& row : rows) {
        std::printf("| %s |", row.label().c_str());
        for (const std::string& shape : thin_shapes) {
          const Summary s = summarize(row.scores(), cases_where(cases, [&](const Case& c) {
                                        return c.level.factor == level.factor && c.shape == shape;
                                      }));
          std::printf(" %.2f |", s.p95);
        }
        std::printf("\n");
      }
    }
  }

  // Every setting, per level, on the output its family is chosen by.
  std::printf("\n## Every setting: mean / p95 px, turning, components wrong, per level (potrace on its paths, the rest "
              "on their masks)\n\n| method | setting |");
  for (const NoiseLevel& level : levels) std::printf(" %s |", level.name().c_str());
  std::printf("\n|---|---|");
  for (std::size_t n = 0; n < levels.size(); ++n) std::printf("---:|");
  std::printf("\n");
  for (const Run& run : runs) {
    std::printf("| %s | %s |", run.family.c_str(), run.setting.c_str());
    for (const NoiseLevel& level : levels) {
      const Summary s =
          summarize(primary(run), cases_where(cases, [&](const Case& c) { return c.level.factor == level.factor; }));
      std::printf(" %.2f / %.2f / %.2f / %d |", s.mean, s.p95, s.turning, s.components_wrong);
    }
    std::printf("\n");
  }
}

}  // namespace curvesmooth::bench
