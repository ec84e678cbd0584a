// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/IteratedRace.h"

#include "base/ParallelFor.h"
#include "core/tuning/Statistics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace dtf::core {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Type = TuningParameter::Type;

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
} // namespace

IteratedRace::IteratedRace(TuningSpace space, Scenario scenario, int instanceCount)
    : space_(std::move(space)), scenario_(scenario), instanceCount_(instanceCount), rng_(scenario.seed),
      budget_(scenario, space_.freeCount()), iterationsWanted_(budget_.iterations()) {
    if (instanceCount_ < 1) {
        throw std::invalid_argument("tuning needs at least one instance");
    }
    if (scenario_.firstTest < 1 || scenario_.eachTest < 1 || scenario_.firstTest % scenario_.eachTest != 0) {
        throw std::invalid_argument("firstTest must be a positive multiple of eachTest");
    }
}

IteratedRace::~IteratedRace() = default;

void IteratedRace::extendEntries(long long needed) {
    // Each pass over the instances in a fresh random order (or file order), every entry with its own seed.
    while (static_cast<long long>(entries_.size()) < needed) {
        if (scenario_.deterministic && static_cast<int>(entries_.size()) >= instanceCount_) {
            return;
        }
        std::vector<int> order(static_cast<std::size_t>(instanceCount_));
        std::iota(order.begin(), order.end(), 0);
        if (scenario_.sampleInstances) {
            rng_.shuffle(order.data(), instanceCount_);
        }
        for (int i : order) {
            entries_.push_back({i, static_cast<std::uint64_t>(rng_.uniformInt(1, 2147483647))});
        }
    }
}

void IteratedRace::updateModels(int j, int newCount) {
    const auto& ps = space_.parameters();
    const int d = budget_.freeParameters();
    std::map<int, SamplingModel> next;
    for (int e : elites_) {
        SamplingModel m;
        if (const auto it = models_.find(e); it != models_.end()) {
            m = it->second;
        } else {
            const int parent = parents_[static_cast<std::size_t>(e - 1)];
            const auto p = models_.find(parent);
            m = p != models_.end() ? p->second : SamplingModel::initial(space_);
        }
        const Configuration& c = configurations_[static_cast<std::size_t>(e - 1)];
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps[i].type == Type::Categorical) {
                if (c[i].isNa()) {
                    continue;
                }
                const auto k = static_cast<std::size_t>(
                    std::find(ps[i].values.begin(), ps[i].values.end(), c[i].text) - ps[i].values.begin());
                SamplingModel::updateProbabilities(m.probabilities[i], k, j, iterationsWanted_, d,
                                                   scenario_.elitist);
            } else {
                m.sigma[i] = SamplingModel::shrunkSigma(m.sigma[i], newCount, d);
            }
        }
        next[e] = std::move(m);
    }
    models_ = std::move(next);
}

template <typename Draw>
Configuration IteratedRace::allowed(const Draw& draw) {
    // As irace: at most 100 draws for one configuration, then an error (a forbidden file that forbids
    // nearly everything would otherwise hang the run).
    constexpr int kAttempts = 100;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        Configuration c = draw();
        if (!forbidden_.forbids(c)) {
            return c;
        }
    }
    throw std::invalid_argument(forbidden_.source() + ": " + std::to_string(kAttempts) +
                                " configurations drawn in a row were all forbidden");
}

std::pair<std::vector<Configuration>, std::vector<int>> IteratedRace::sampleNew(int count) {
    // Parents chosen by rank: weights nElite, nElite - 1, ..., 1.
    std::vector<Configuration> out;
    std::vector<int> parents;
    const int nElite = static_cast<int>(elites_.size());
    const double total = nElite * (nElite + 1) / 2.0;
    for (int k = 0; k < count; ++k) {
        int parent = 0; // of the draw that was allowed: each draw chooses its parent anew
        out.push_back(allowed([&] {
            double u = rng_.uniform() * total, acc = 0.0;
            parent = elites_.back();
            for (int r = 0; r < nElite; ++r) {
                acc += nElite - r;
                if (u < acc) {
                    parent = elites_[static_cast<std::size_t>(r)];
                    break;
                }
            }
            return models_.at(parent).sampleAround(
                space_, configurations_[static_cast<std::size_t>(parent - 1)], rng_, scenario_.digits);
        }));
        parents.push_back(parent);
    }
    return {out, parents};
}

int IteratedRace::addConfiguration(Configuration c, int parent) {
    const int id = static_cast<int>(configurations_.size()) + 1;
    if (log_) {
        // A resumed run must draw what the log's run drew: a changed seed, space, forbidden or
        // configurations file would give the log's costs to other configurations.
        const auto& logged = log_->loggedSwitches();
        if (const auto it = logged.find(id); it != logged.end()) {
            const std::string now = space_.commandLine(c, scenario_.digits);
            if (now != it->second) {
                throw std::invalid_argument(logPath_ + " was written by another run: its configuration " +
                                            std::to_string(id) + " is `" + it->second + "`, this run's is `" +
                                            now +
                                            "` (was the seed, the parameter file, the forbidden file "
                                            "or the configurations file changed?)");
            }
        }
    }
    configurations_.push_back(std::move(c));
    parents_.push_back(parent);
    results_.emplace_back(entries_.size(), kNaN);
    return static_cast<int>(configurations_.size());
}

BlockDesign IteratedRace::blockDesign(const std::vector<int>& ids, const std::vector<int>& rows) const {
    BlockDesign d;
    d.rows = static_cast<int>(rows.size());
    d.columns = static_cast<int>(ids.size());
    for (int e : rows) {
        for (int id : ids) {
            const double v = result(id, e);
            d.costs.push_back(std::isnan(v) ? std::numeric_limits<double>::infinity()
                                            : v); // not run ranks last
        }
    }
    return d;
}

double IteratedRace::result(int id, int entry) const {
    const auto& r = results_[static_cast<std::size_t>(id - 1)];
    return static_cast<std::size_t>(entry) < r.size() ? r[static_cast<std::size_t>(entry)] : kNaN;
}

void IteratedRace::runStep(const std::vector<int>& ids, int entry, const BatchTargetFunction& target) {
    const Entry& e = entries_[static_cast<std::size_t>(entry)];
    std::vector<double> costs(ids.size(), kNaN);
    std::vector<std::size_t> pending;
    for (std::size_t k = 0; k < ids.size(); ++k) {
        if (const auto it = known_.find({ids[k], entry}); it != known_.end()) {
            costs[k] = it->second; // replayed from the log
        } else {
            pending.push_back(k);
        }
    }
    std::vector<ExperimentRequest> requests;
    for (const std::size_t k : pending) {
        requests.push_back(
            {&configurations_[static_cast<std::size_t>(ids[k] - 1)], ids[k], e.instance, e.seed});
    }
    if (!requests.empty()) {
        const std::vector<double> got = target(requests);
        if (stop_.stop_requested()) {
            // Stopped while the step ran: its costs may be incomplete, so none is kept or logged; the run
            // resumes from the step before, as if stopped before it.
            cancelled_ = true;
            return;
        }
        if (got.size() != requests.size()) {
            throw std::logic_error("the target returned " + std::to_string(got.size()) + " costs for " +
                                   std::to_string(requests.size()) + " experiments");
        }
        for (std::size_t n = 0; n < pending.size(); ++n) {
            costs[pending[n]] = got[n];
        }
    }
    // In configuration order, never in order of arrival.
    for (std::size_t k = 0; k < ids.size(); ++k) {
        auto& r = results_[static_cast<std::size_t>(ids[k] - 1)];
        if (r.size() < entries_.size()) {
            r.resize(entries_.size(), kNaN);
        }
        r[static_cast<std::size_t>(entry)] = costs[k];
        experiments_.push_back({ids[k], entry, e.instance, e.seed, costs[k]});
        ++used_;
    }
}

void IteratedRace::commitStep(int iteration, int step) {
    if (log_) {
        log_->commit(iteration, step, experiments_, configurations_, elites_);
    }
}

void IteratedRace::report(int iteration, int step, const std::vector<int>& alive) {
    if (!progress_) {
        return;
    }
    TuningProgress p;
    p.used = used_;
    p.budget = scenario_.maxExperiments;
    p.iteration = iteration;
    p.raceStep = step;
    p.alive = static_cast<int>(alive.size());
    double best = std::numeric_limits<double>::infinity();
    for (int id : alive) {
        double sum = 0.0;
        int n = 0;
        for (double v : results_[static_cast<std::size_t>(id - 1)]) {
            if (!std::isnan(v)) {
                sum += v;
                ++n;
            }
        }
        if (n > 0 && sum / n < best) {
            best = sum / n;
            p.best = id;
        }
    }
    p.bestMeanCost = best;
    p.elapsedSeconds = now() - startSeconds_;
    p.estimatedSecondsLeft = used_ > 0
                                 ? p.elapsedSeconds * static_cast<double>(scenario_.maxExperiments - used_) /
                                       static_cast<double>(used_)
                                 : 0.0;
    progress_(p);
}

std::vector<int> IteratedRace::race(std::vector<int> ids, long long budget, int iteration,
                                    const BatchTargetFunction& target) {
    const int te = scenario_.eachTest;
    // The order of entries: in iteration 1, from the first unused one on; later (elitist), the new ones
    // first, then every entry seen before (shuffled), then further unused ones.
    std::vector<int> order;
    const int seen = nextEntry_;
    extendEntries(nextEntry_ + budget / std::max(1, budget_.minimumSurvivors()) + 64);
    if (!iterationElites_.empty() &&
        scenario_.elitist) { // a race after the first (iteration 1 may be skipped)
        for (int k = 0; k < scenario_.elitistNewInstances && seen + k < static_cast<int>(entries_.size());
             ++k) {
            order.push_back(seen + k);
        }
        std::vector<int> old(static_cast<std::size_t>(seen));
        std::iota(old.begin(), old.end(), 0);
        if (scenario_.sampleInstances) {
            rng_.shuffle(old.data(), seen);
        }
        order.insert(order.end(), old.begin(), old.end());
        for (int k = seen + scenario_.elitistNewInstances; k < static_cast<int>(entries_.size()); ++k) {
            order.push_back(k);
        }
    } else {
        for (int k = seen; k < static_cast<int>(entries_.size()); ++k) {
            order.push_back(k);
        }
    }
    for (auto& r : results_) {
        r.resize(entries_.size(), kNaN);
    }
    // Elite protection: an elite stays until the race has passed every old entry it has a result on.
    std::map<int, int> eliteCount;
    for (int id : ids) {
        int n = 0;
        for (int k = 0; k < seen; ++k) {
            n += !std::isnan(result(id, k));
        }
        if (n > 0) {
            eliteCount[id] = n;
        }
    }
    std::vector<int> alive = ids;
    std::vector<int> rows; // the entries of this race so far
    long long spent = 0;
    int noElimination = 0;
    for (std::size_t t = 1; t <= order.size(); ++t) {
        if (stop_.stop_requested()) {
            cancelled_ = true;
            break;
        }
        const int entry = order[t - 1];
        std::vector<int> toRun;
        for (int id : alive) {
            if (std::isnan(result(id, entry))) {
                toRun.push_back(id);
            }
        }
        const bool past = static_cast<int>(t) > scenario_.firstTest;
        if (past && static_cast<int>(alive.size()) <= budget_.minimumSurvivors()) {
            break;
        }
        if (past && (static_cast<int>(t) - 1) % te == 0 &&
            spent + static_cast<long long>(toRun.size()) * te > budget) {
            break;
        }
        if (scenario_.elitist && scenario_.elitistLimit != 0 && noElimination >= scenario_.elitistLimit) {
            break;
        }
        if (toRun.empty()) { // everybody alive has this entry already (elites on old entries): no test
            rows.push_back(entry);
            for (auto& [id, n] : eliteCount) {
                n -= n > 0 && !std::isnan(result(id, entry));
            }
            continue;
        }
        runStep(toRun, entry, target);
        if (cancelled_) {
            break;
        }
        spent += static_cast<long long>(toRun.size());
        if (entry >= nextEntry_) {
            nextEntry_ = entry + 1;
        }
        rows.push_back(entry);
        for (auto& [id, n] : eliteCount) {
            if (entry < seen && !std::isnan(result(id, entry)) && n > 0) {
                --n;
            }
        }
        // A configuration that returned infinity is out at once.
        std::erase_if(alive, [&](int id) { return std::isinf(result(id, entry)) && result(id, entry) > 0; });
        const std::size_t before = alive.size();
        if (static_cast<int>(t) >= scenario_.firstTest && static_cast<int>(t) % te == 0 && alive.size() > 1) {
            std::vector<int> keep;
            if (alive.size() == 2) {
                std::vector<double> x, y;
                for (int e : rows) {
                    x.push_back(result(alive[0], e));
                    y.push_back(result(alive[1], e));
                }
                const bool firstBetter =
                    std::equal(x.begin(), x.end(), y.begin(), [](double a, double b) { return a <= b; });
                const bool secondBetter =
                    std::equal(y.begin(), y.end(), x.begin(), [](double a, double b) { return a <= b; });
                if (firstBetter && !secondBetter) {
                    keep = {alive[0]};
                } else if (secondBetter && !firstBetter) {
                    keep = {alive[1]};
                } else {
                    const WilcoxonResult w = wilcoxonPaired(x, y);
                    if (w.pValue < 1.0 - scenario_.confidence) {
                        keep = {w.pseudoMedian <= 0.0 ? alive[0] : alive[1]};
                    } else {
                        keep = alive;
                    }
                }
            } else {
                const FriedmanResult f = friedman(blockDesign(alive, rows), scenario_.confidence);
                for (int k : f.survivors) {
                    keep.push_back(alive[static_cast<std::size_t>(k)]);
                }
            }
            for (const auto& [id, n] : eliteCount) { // protected elites come back
                if (n > 0 && std::find(keep.begin(), keep.end(), id) == keep.end() &&
                    std::find(alive.begin(), alive.end(), id) != alive.end()) {
                    keep.push_back(id);
                }
            }
            std::sort(keep.begin(), keep.end());
            alive = keep;
        }
        const bool protecting =
            std::any_of(eliteCount.begin(), eliteCount.end(), [](const auto& e) { return e.second > 0; });
        if (scenario_.elitist && !protecting && past && static_cast<int>(t) % te == 0) {
            noElimination = alive.size() == before ? noElimination + 1 : 0;
        }
        commitStep(iteration, static_cast<int>(t));
        report(iteration, static_cast<int>(t), alive);
    }
    // Rank the survivors by their rank sums over the rows of this race (all of them have run every row).
    if (alive.size() > 1 && !rows.empty()) {
        const std::vector<double> sums = friedman(blockDesign(alive, rows), scenario_.confidence).rankSums;
        std::vector<std::size_t> idx(alive.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
            return sums[a] != sums[b] ? sums[a] < sums[b] : alive[a] < alive[b];
        });
        std::vector<int> ranked;
        for (std::size_t k : idx) {
            ranked.push_back(alive[k]);
        }
        alive = ranked;
    }
    return alive;
}

TuningResult IteratedRace::run(const TargetFunction& target) {
    const int threads = scenario_.parallel;
    return run(BatchTargetFunction([&target, threads](const std::vector<ExperimentRequest>& requests) {
        std::vector<double> costs(requests.size());
        base::parallelFor(requests.size(), threads, [&](std::size_t n) {
            const ExperimentRequest& r = requests[n];
            costs[n] = target(*r.configuration, r.configurationId, r.instance, r.seed);
        });
        return costs;
    }));
}

TuningResult IteratedRace::run(const BatchTargetFunction& target) {
    startSeconds_ = now();
    const long long budget = scenario_.maxExperiments;
    const int minimumSurvivors = budget_.minimumSurvivors();
    if (budget < budget_.minimum()) {
        throw std::invalid_argument("maxExperiments = " + std::to_string(budget) + " is too small: with " +
                                    std::to_string(budget_.freeParameters()) +
                                    " free parameters irace needs at least " +
                                    std::to_string(budget_.minimum()));
    }
    if (!logPath_.empty()) { // resume: what the log holds is replayed, not run again
        log_ = std::make_unique<ExperimentLog>(logPath_, space_, scenario_);
        for (const Experiment& x : log_->resume()) {
            known_[{x.configuration, x.entry}] = x.cost;
        }
    }
    for (std::size_t k = 0; k < initial_.size(); ++k) {
        const std::string problem = space_.problem(initial_[k]);
        if (!problem.empty()) {
            throw std::invalid_argument("initial configuration " + std::to_string(k + 1) + ": " + problem);
        }
        if (const auto* rule = forbidden_.forbidding(initial_[k])) {
            throw std::invalid_argument("initial configuration " + std::to_string(k + 1) +
                                        " is forbidden by " + forbidden_.source() + ":" +
                                        std::to_string(rule->line));
        }
    }
    extendEntries((budget + minimumSurvivors - 1) / minimumSurvivors);
    // The initial configurations take the first ids, as in irace, whether or not the first race has room
    // for all of them.
    for (const Configuration& c : initial_) {
        addConfiguration(c, 0);
    }
    int iterations = iterationsWanted_;
    int completed = 0;
    for (int j = 1;; ++j) {
        const long long remaining = budget - used_;
        if (remaining <= 0 || cancelled_) {
            break;
        }
        if (j > iterations) {
            if (scenario_.nbIterations > 0) {
                break;
            }
            iterations = j;
        }
        iterationsWanted_ = iterations;
        // irace's nbExperimentsPerIteration, kept within what is left so that the budget is never exceeded.
        const long long bj = scenario_.nbExperimentsPerIteration > 0
                                 ? std::min(remaining, scenario_.nbExperimentsPerIteration)
                                 : remaining / (iterations - j + 1);
        const int nElite = static_cast<int>(elites_.size());
        int nj = budget_.configurationsFor(j, bj, nextEntry_, nElite);
        if (scenario_.nbConfigurations > 0) { // as irace: fewer if asked, never more than the budget allows
            if (scenario_.nbConfigurations <= nj) {
                nj = scenario_.nbConfigurations;
            } else if (bj < remaining && scenario_.nbExperimentsPerIteration == 0) {
                continue; // not enough for this iteration; the next has more
            } else {
                break; // no later iteration will have more (irace would skip on forever here)
            }
        }
        const long long mu = budget_.muPrime();
        // The first race is the first one run: with nbConfigurations, iteration 1 may have been skipped.
        const bool firstRace = iterationElites_.empty();
        if (nj <= minimumSurvivors || (!firstRace && nj <= nElite)) {
            break;
        }
        if (scenario_.elitist && !firstRace &&
            static_cast<long long>(nj - nElite) * mu +
                    static_cast<long long>(nElite) * std::min<long long>(scenario_.elitistNewInstances, mu) >
                bj) {
            break;
        }
        if (!scenario_.elitist && static_cast<long long>(nj) * mu > bj) {
            break;
        }
        // New configurations: uniform in iteration 1; later from the elites' models, parents chosen by rank.
        std::vector<int> raceIds = elites_;
        const int newCount = nj - nElite;
        if (firstRace) {
            const int fromFile = std::min(nj, static_cast<int>(initial_.size()));
            for (int id = 1; id <= fromFile; ++id) {
                raceIds.push_back(id);
            }
            for (int k = fromFile; k < newCount; ++k) {
                raceIds.push_back(addConfiguration(
                    allowed([&] { return sampleUniform(space_, rng_, scenario_.digits); }), 0));
            }
        } else {
            updateModels(j, newCount);
            auto [fresh, parents] = sampleNew(newCount);
            if (scenario_.softRestart) {
                const double threshold = scenario_.softRestartThreshold >= 0.0
                                             ? scenario_.softRestartThreshold
                                             : std::pow(10.0, -scenario_.digits);
                // Soft restart: if any two of the race set are alike, widen the models involved and sample
                // once more.
                std::vector<const Configuration*> all;
                std::vector<int> owner;
                for (int e : elites_) {
                    all.push_back(&configurations_[static_cast<std::size_t>(e - 1)]);
                    owner.push_back(e);
                }
                for (std::size_t k = 0; k < fresh.size(); ++k) {
                    all.push_back(&fresh[k]);
                    owner.push_back(parents[k]);
                }
                std::vector<int> involved;
                for (std::size_t a = 0; a < all.size(); ++a) {
                    for (std::size_t b = a + 1; b < all.size(); ++b) {
                        if (similarConfigurations(space_, *all[a], *all[b], threshold)) {
                            involved.push_back(owner[a]);
                            involved.push_back(owner[b]);
                        }
                    }
                }
                if (!involved.empty()) {
                    std::sort(involved.begin(), involved.end());
                    involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
                    for (int e : involved) {
                        models_.at(e).widen(newCount, budget_.freeParameters());
                    }
                    std::tie(fresh, parents) = sampleNew(newCount);
                }
            }
            for (std::size_t k = 0; k < fresh.size(); ++k) {
                raceIds.push_back(addConfiguration(std::move(fresh[k]), parents[k]));
            }
        }
        std::vector<int> ranked = race(raceIds, bj, j, target);
        if (cancelled_) {
            break;
        }
        // The elites: the best min(alive, N^min), duplicates dropped (the better-ranked copy kept; irace
        // keeps the lowest id, see docs/iterated-frace.md).
        std::vector<int> elites;
        for (int id : ranked) {
            const bool duplicate = std::any_of(elites.begin(), elites.end(), [&](int e) {
                return configurations_[static_cast<std::size_t>(e - 1)] ==
                       configurations_[static_cast<std::size_t>(id - 1)];
            });
            if (!duplicate && static_cast<int>(elites.size()) < minimumSurvivors) {
                elites.push_back(id);
            }
        }
        if (firstRace) {
            for (int e : elites) {
                models_[e] = SamplingModel::initial(space_);
            }
        }
        elites_ = elites;
        iterationElites_.push_back(elites);
        completed = j;
    }
    commitStep(completed, 0); // the final checkpoint, whatever the time since the last
    TuningResult out;
    out.elites = elites_;
    out.configurations = configurations_;
    out.experiments = experiments_;
    out.iterationElites = iterationElites_;
    out.used = used_;
    out.iterations = completed;
    out.cancelled = cancelled_;
    return out;
}

} // namespace dtf::core
