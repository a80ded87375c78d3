#include "gap/selection.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "gap/statistics.h"

namespace hongsim::gap {
namespace {

// Sufficient statistics of a least-squares problem: G = S'S, g = S'r, rr = r'r, rows.
struct Gram {
  Eigen::MatrixXd G;
  Eigen::VectorXd g;
  double rr = 0, rows = 0;
  void add(const Gram& o, double w = 1) { G += w * o.G; g += w * o.g; rr += w * o.rr; rows += w * o.rows; }
};

std::vector<int> columns_of(const std::vector<std::vector<int>>& groups, const std::vector<int>& entries) {
  std::vector<int> cols;
  for (int e : entries) cols.insert(cols.end(), groups[e].begin(), groups[e].end());
  return cols;
}

// Residual sum of squares after fitting the columns `cols`; theta on the same columns.
double rss(const Gram& gram, const std::vector<int>& cols, Eigen::VectorXd* theta = nullptr) {
  if (cols.empty()) return gram.rr;
  const int k = static_cast<int>(cols.size());
  Eigen::MatrixXd A(k, k);
  Eigen::VectorXd b(k);
  for (int i = 0; i < k; ++i) {
    b[i] = gram.g[cols[i]];
    for (int j = 0; j < k; ++j) A(i, j) = gram.G(cols[i], cols[j]);
  }
  // A small ridge keeps a degenerate pair (collinear sensitivities) solvable.
  A.diagonal().array() += 1e-12 * (A.diagonal().maxCoeff() + 1e-300);
  const Eigen::VectorXd x = A.ldlt().solve(b);
  if (theta) *theta = x;
  return std::max(0.0, gram.rr - b.dot(x));
}

// Per-time-block Gram statistics of a problem, so a bootstrap resample is a sum of blocks.
struct BlockGrams {
  std::vector<Gram> blocks;
  Gram total;
};

BlockGrams block_grams(const SelectionProblem& pr, const Eigen::VectorXd& r) {
  const Eigen::Index P = pr.S.cols();
  std::map<int, int> index;
  for (int b : pr.block) index.emplace(b, static_cast<int>(index.size()));
  const Gram zero{Eigen::MatrixXd::Zero(P, P), Eigen::VectorXd::Zero(P), 0, 0};
  BlockGrams out{std::vector<Gram>(index.size(), zero), zero};
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    Gram& g = out.blocks[index[pr.block[i]]];
    const auto s = pr.S.row(i);
    g.G.noalias() += s.transpose() * s;
    g.g += s.transpose() * r[i];
    g.rr += r[i] * r[i];
    g.rows += 1;
  }
  for (const auto& b : out.blocks) out.total.add(b);
  return out;
}

// The step test of adding `add` to `chosen` on one (possibly resampled: `share` of the rows)
// problem.
SelectionStep test_addition(const Gram& gram, const SelectionProblem& pr, const std::vector<int>& chosen, int add,
                            double share) {
  const double n_eff = pr.n_eff() * share, floor_ss = pr.floor_ss * share;
  const double rss_now = rss(gram, columns_of(pr.groups, chosen));
  auto trial = chosen;
  trial.push_back(add);
  const double rss_new = rss(gram, columns_of(pr.groups, trial));
  const double q = static_cast<double>(pr.groups[add].size());
  const double p_after = static_cast<double>(columns_of(pr.groups, trial).size());
  const double sigma2 = pr.kappa * rss_new / std::max(1.0, floor_ss - pr.kappa * p_after);
  SelectionStep s;
  s.entry = add;
  s.f = sigma2 > 0 ? (rss_now - rss_new) / q / sigma2 : 0.0;
  s.p = f_test_p(s.f, q, std::max(1.0, n_eff - p_after));
  s.delta_bic = n_eff * std::log(std::max(rss_new, 1e-300) / std::max(rss_now, 1e-300)) + q * std::log(n_eff);
  const double excess = pr.reference_excess > 0 ? pr.reference_excess * share : rss_now - floor_ss;
  s.explained = excess > 0 ? (rss_now - rss_new) / excess : 0.0;  // nothing to explain: nothing explained
  return s;
}

bool passes(const SelectionStep& s, const SelectionOptions& o) {
  return s.p < o.alpha && s.delta_bic < 0 && s.explained >= o.min_share;
}

SelectionStep best_addition(const Gram& gram, const SelectionProblem& pr, const std::vector<int>& chosen,
                            const SelectionOptions& o) {
  const auto& groups = pr.groups;
  SelectionStep best{-1, 0, 1, 0, 0};
  if (static_cast<int>(chosen.size()) >= o.max_entries) return best;
  double best_rss = 1e300;
  for (int e = 0; e < static_cast<int>(groups.size()); ++e) {
    if (groups[e].empty() || std::find(chosen.begin(), chosen.end(), e) != chosen.end()) continue;
    auto trial = chosen;
    trial.push_back(e);
    const double r = rss(gram, columns_of(groups, trial));
    if (r < best_rss) { best_rss = r; best.entry = e; }
  }
  if (best.entry < 0) return best;
  const SelectionStep s = test_addition(gram, pr, chosen, best.entry, 1.0);
  return passes(s, o) ? s : SelectionStep{-1, s.f, s.p, s.delta_bic, s.explained};
}

double canonical_correlation(const Eigen::MatrixXd& G, const std::vector<int>& a, const std::vector<int>& b) {
  auto block = [&](const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd m(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) m(i, j) = G(r[i], c[j]);
    return m;
  };
  auto inv_sqrt = [](const Eigen::MatrixXd& m) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(m);
    Eigen::VectorXd l = es.eigenvalues();
    for (Eigen::Index i = 0; i < l.size(); ++i) l[i] = l[i] > 1e-300 ? 1 / std::sqrt(l[i]) : 0;
    return Eigen::MatrixXd(es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose());
  };
  const Eigen::MatrixXd c = inv_sqrt(block(a, a)) * block(a, b) * inv_sqrt(block(b, b));
  return Eigen::JacobiSVD<Eigen::MatrixXd>(c).singularValues()(0);
}

}  // namespace

SelectionStep next_entry(const SelectionProblem& pr, const std::vector<int>& chosen, const SelectionOptions& o) {
  return best_addition(block_grams(pr, pr.r).total, pr, chosen, o);
}

Eigen::VectorXd linear_estimate(const SelectionProblem& pr, const std::vector<int>& entries) {
  const Gram g = block_grams(pr, pr.r).total;
  const auto cols = columns_of(pr.groups, entries);
  Eigen::VectorXd x, theta = Eigen::VectorXd::Zero(pr.S.cols());
  rss(g, cols, &x);
  for (std::size_t i = 0; i < cols.size(); ++i) theta[cols[i]] = x[i];
  return theta;
}

Screening screen_entries(const SelectionProblem& pr) {
  const Gram g = block_grams(pr, pr.r).total;
  const int n = static_cast<int>(pr.groups.size());
  Screening s;
  s.alone.assign(n, 0.0);
  const double excess = std::max(pr.reference_excess > 0 ? pr.reference_excess : g.rr - pr.floor_ss, 1e-300);
  for (int e = 0; e < n; ++e)
    if (!pr.groups[e].empty()) s.alone[e] = std::clamp((g.rr - rss(g, pr.groups[e])) / excess, 0.0, 1.0);
  s.collinearity = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (!pr.groups[a].empty() && !pr.groups[b].empty())
        s.collinearity(a, b) = s.collinearity(b, a) = canonical_correlation(g.G, pr.groups[a], pr.groups[b]);
  return s;
}

std::vector<double> bootstrap_confidence(const SelectionProblem& pr, const std::vector<int>& chosen,
                                         const std::vector<Eigen::VectorXd>& contribution, const SelectionOptions& o) {
  const int n = static_cast<int>(pr.groups.size());
  // One block decomposition per question: the final residual for additions, and the final
  // residual with entry e's own contribution put back for each chosen e.
  const BlockGrams base = block_grams(pr, pr.r);
  std::vector<BlockGrams> without(n);
  for (int e : chosen) without[e] = block_grams(pr, pr.r + contribution[e]);
  const int n_blocks = static_cast<int>(base.blocks.size());
  std::vector<double> conf(n, 0.0);
  if (o.bootstrap <= 0 || n_blocks == 0) return conf;
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<int> pick(0, n_blocks - 1);
  std::vector<int> counts(n_blocks);
  for (int b = 0; b < o.bootstrap; ++b) {
    std::fill(counts.begin(), counts.end(), 0);
    for (int k = 0; k < n_blocks; ++k) ++counts[pick(rng)];
    auto resample = [&](const BlockGrams& bg) {
      Gram g{Eigen::MatrixXd::Zero(pr.S.cols(), pr.S.cols()), Eigen::VectorXd::Zero(pr.S.cols()), 0, 0};
      for (int k = 0; k < n_blocks; ++k)
        if (counts[k]) g.add(bg.blocks[k], counts[k]);
      return g;
    };
    const Gram g = resample(base);
    const double share = g.rows / base.total.rows;
    for (int e = 0; e < n; ++e) {
      if (pr.groups[e].empty()) continue;
      const bool is_chosen = std::find(chosen.begin(), chosen.end(), e) != chosen.end();
      if (is_chosen) {
        std::vector<int> others;
        for (int c : chosen)
          if (c != e) others.push_back(c);
        conf[e] += passes(test_addition(resample(without[e]), pr, others, e, share), o) ? 1.0 / o.bootstrap : 0.0;
      } else {
        conf[e] += passes(test_addition(g, pr, chosen, e, share), o) ? 1.0 / o.bootstrap : 0.0;
      }
    }
  }
  return conf;
}

}  // namespace hongsim::gap
