// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/tuning/IteratedRace.h"

#include "core/ParallelFor.h"
#include "core/tuning/Statistics.h"
#include "sim/io/AtomicFile.h"

#include <boost/math/distributions/normal.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unistd.h>

namespace dtf::core::tuning {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Type = TuningParameter::Type;

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// R's round(x, digits) (half to even at the last digit, as R's IEC 60559 rounding).
double roundTo(double x, int digits) {
    const double scale = std::pow(10.0, digits);
    return std::nearbyint(x * scale) / scale;
}

/// A draw of N(mean, sigma) truncated to [lo, hi], by inversion of the normal distribution.
double truncatedNormal(sim::RandomGenerator& rng, double mean, double sigma, double lo, double hi) {
    if (!(sigma > 0.0) || lo >= hi) {
        return std::clamp(mean, lo, hi);
    }
    const boost::math::normal n(mean, sigma);
    const double a = boost::math::cdf(n, lo), b = boost::math::cdf(n, hi);
    if (!(b > a)) { // the interval lies far in a tail: the nearest end
        return mean < lo ? lo : hi;
    }
    const double u = a + (b - a) * rng.uniform();
    const double x = boost::math::quantile(n, std::clamp(u, 1e-300, 1.0 - 1e-16));
    return std::clamp(x, lo, hi);
}
} // namespace

IteratedRace::IteratedRace(TuningSpace space, Scenario scenario, int instanceCount)
    : space_(std::move(space)), scenario_(scenario), instanceCount_(instanceCount), rng_(scenario.seed) {
    if (instanceCount_ < 1) {
        throw std::invalid_argument("tuning needs at least one instance");
    }
    if (scenario_.firstTest < 1 || scenario_.eachTest < 1 || scenario_.firstTest % scenario_.eachTest != 0) {
        throw std::invalid_argument("firstTest must be a positive multiple of eachTest");
    }
    freeParameters_ = std::max(1, space_.freeCount());
    iterationsWanted_ =
        scenario_.nbIterations > 0 ? scenario_.nbIterations : defaultIterations(freeParameters_);
    minimumSurvivors_ =
        scenario_.minNbSurvival > 0 ? scenario_.minNbSurvival : defaultIterations(freeParameters_);
    muPrime_ = std::max(scenario_.mu, scenario_.firstTest);
}

IteratedRace::~IteratedRace() {
    if (log_ != nullptr) {
        std::fclose(log_);
    }
    if (checkpoint_ >= 0) {
        close(checkpoint_);
    }
}

int IteratedRace::defaultIterations(int d) {
    return static_cast<int>(std::floor(2.0 + std::log2(static_cast<double>(std::max(1, d)))));
}

long long IteratedRace::minimumBudget() const {
    const long long nMin = minimumSurvivors_, nIter = iterationsWanted_;
    const long long te = scenario_.eachTest, tn = scenario_.elitistNewInstances, mu = muPrime_;
    if (!scenario_.elitist) {
        return (nMin + 1) * nIter * (mu + 5 * te);
    }
    if (nIter <= 5) {
        return (nMin + 1) * nIter * (mu + te + (nIter - 1) * std::max(te, tn));
    }
    return (nMin + 1) * nIter * (mu + te + (nIter - 5) * tn + 5 * std::max(te, tn));
}

int IteratedRace::configurationsFor(int j, long long budget, int entriesSeen, int elites) const {
    const long long te = scenario_.eachTest, tn = scenario_.elitistNewInstances;
    const long long base = muPrime_ + te * std::min(5, j);
    if (j == 1 || !scenario_.elitist) {
        return static_cast<int>(std::min<long long>(1024, budget / base));
    }
    const long long cover = (entriesSeen + tn + te - 1) / te * te;
    return static_cast<int>(std::min<long long>(
        1024, (budget + static_cast<long long>(elites) * entriesSeen) / std::max(base, cover)));
}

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

Configuration IteratedRace::sampleUniform() {
    const auto& ps = space_.parameters();
    Configuration c(ps.size(), Value::na());
    for (int i : space_.order()) {
        const TuningParameter& p = ps[static_cast<std::size_t>(i)];
        if (!space_.isActive(i, c)) {
            continue;
        }
        if (!p.isNumeric()) {
            c[static_cast<std::size_t>(i)] = Value::of(p.values[static_cast<std::size_t>(
                rng_.uniformInt(0, static_cast<std::int64_t>(p.values.size()) - 1))]);
            continue;
        }
        const double lo = space_.lowerBound(i, c), hi = space_.upperBound(i, c);
        double v = 0.0;
        if (p.type == Type::Integer) {
            if (p.logScale) {
                v = std::floor(std::exp(rng_.uniform(std::log(lo), std::log(hi + 1.0))));
            } else {
                v = std::floor(rng_.uniform(lo, hi + 1.0));
            }
            v = std::min(v, hi);
        } else {
            v = p.logScale ? std::exp(rng_.uniform(std::log(lo), std::log(hi))) : rng_.uniform(lo, hi);
            v = std::clamp(roundTo(v, scenario_.digits), lo, hi);
        }
        c[static_cast<std::size_t>(i)] = Value::of(v);
    }
    return c;
}

IteratedRace::Model IteratedRace::initialModel() const {
    const auto& ps = space_.parameters();
    Model m;
    m.probabilities.resize(ps.size());
    m.sigma.assign(ps.size(), 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const TuningParameter& p = ps[i];
        if (p.type == Type::Categorical) {
            m.probabilities[i].assign(p.values.size(), 1.0 / static_cast<double>(p.values.size()));
        } else if (p.type == Type::Ordinal) {
            m.sigma[i] = (static_cast<double>(p.values.size()) - 1.0) / 2.0;
        } else if (p.logScale || !p.lower.names().empty() || !p.upper.names().empty()) {
            m.sigma[i] = 0.5; // a fraction of the (log or dependent) range
        } else {
            m.sigma[i] = (p.upper.evaluateWith({}).number - p.lower.evaluateWith({}).number) / 2.0;
        }
    }
    m.sigmaInitial = m.sigma;
    return m;
}

void IteratedRace::updateProbabilities(std::vector<double>& prob, std::size_t chosen, int j, int iterations,
                                       int freeParameters, bool elitist) {
    const double w = (j - 1.0) / iterations;
    for (double& v : prob) {
        v *= 1.0 - w;
    }
    prob[chosen] += w;
    double sum = std::accumulate(prob.begin(), prob.end(), 0.0);
    for (double& v : prob) {
        v /= sum;
    }
    if (elitist) { // cap at 0.2^(1/d), then normalise again
        const double cap = std::pow(0.2, 1.0 / freeParameters);
        for (double& v : prob) {
            v = std::min(v, cap);
        }
        sum = std::accumulate(prob.begin(), prob.end(), 0.0);
        for (double& v : prob) {
            v /= sum;
        }
    }
}

double IteratedRace::shrunkSigma(double sigma, int newCount, int freeParameters) {
    return sigma * std::pow(1.0 / std::max(1, newCount), 1.0 / freeParameters);
}

void IteratedRace::updateModels(int j, int newCount) {
    const auto& ps = space_.parameters();
    std::map<int, Model> next;
    for (int e : elites_) {
        Model m;
        if (const auto it = models_.find(e); it != models_.end()) {
            m = it->second;
        } else {
            const int parent = parents_[static_cast<std::size_t>(e - 1)];
            const auto p = models_.find(parent);
            m = p != models_.end() ? p->second : initialModel();
        }
        const Configuration& c = configurations_[static_cast<std::size_t>(e - 1)];
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps[i].type == Type::Categorical) {
                if (c[i].isNa()) {
                    continue;
                }
                const auto k = static_cast<std::size_t>(
                    std::find(ps[i].values.begin(), ps[i].values.end(), c[i].text) - ps[i].values.begin());
                updateProbabilities(m.probabilities[i], k, j, iterationsWanted_, freeParameters_,
                                    scenario_.elitist);
            } else {
                m.sigma[i] = shrunkSigma(m.sigma[i], newCount, freeParameters_);
            }
        }
        next[e] = std::move(m);
    }
    models_ = std::move(next);
}

Configuration IteratedRace::sampleFrom(int parentId) {
    const auto& ps = space_.parameters();
    const Configuration& parent = configurations_[static_cast<std::size_t>(parentId - 1)];
    const Model& m = models_.at(parentId);
    Configuration c(ps.size(), Value::na());
    for (int i : space_.order()) {
        const auto k = static_cast<std::size_t>(i);
        const TuningParameter& p = ps[k];
        if (!space_.isActive(i, c)) {
            continue;
        }
        if (p.type == Type::Categorical) {
            const auto& prob = m.probabilities[k];
            double u = rng_.uniform(), acc = 0.0;
            std::size_t pick = prob.size() - 1;
            for (std::size_t v = 0; v < prob.size(); ++v) {
                acc += prob[v];
                if (u < acc) {
                    pick = v;
                    break;
                }
            }
            c[k] = Value::of(p.values[pick]);
            continue;
        }
        if (p.type == Type::Ordinal) {
            const double levels = static_cast<double>(p.values.size());
            double index = 0.0;
            if (parent[k].isNa()) {
                index = std::floor(rng_.uniform(0.0, levels));
            } else {
                const double at = static_cast<double>(
                    std::find(p.values.begin(), p.values.end(), parent[k].text) - p.values.begin());
                index = std::floor(truncatedNormal(rng_, at + 0.5, m.sigma[k], 0.0, levels));
            }
            c[k] = Value::of(p.values[static_cast<std::size_t>(std::min(index, levels - 1.0))]);
            continue;
        }
        const double lo = space_.lowerBound(i, c), hi = space_.upperBound(i, c);
        const bool relative = p.logScale || !p.lower.names().empty() || !p.upper.names().empty();
        const bool usable = !parent[k].isNa() && parent[k].number >= lo && parent[k].number <= hi;
        double v = 0.0;
        if (!usable) { // no usable parent value: uniform, as for iteration 1
            if (p.type == Type::Integer) {
                v = std::min(std::floor(rng_.uniform(lo, hi + 1.0)), hi);
            } else {
                v = roundTo(rng_.uniform(lo, hi), scenario_.digits);
            }
        } else if (p.logScale) {
            const double top = p.type == Type::Integer ? hi + 1.0 : hi;
            const double a = std::log(lo), b = std::log(top);
            const double x =
                (std::log(parent[k].number + (p.type == Type::Integer ? 0.5 : 0.0)) - a) / (b - a);
            v = std::exp(a + (b - a) * truncatedNormal(rng_, x, m.sigma[k], 0.0, 1.0));
            v = p.type == Type::Integer ? std::min(std::floor(v), hi) : roundTo(v, scenario_.digits);
        } else if (p.type == Type::Integer) {
            const double sigma = relative ? m.sigma[k] * (hi + 1.0 - lo) : m.sigma[k];
            v = std::min(std::floor(truncatedNormal(rng_, parent[k].number + 0.5, sigma, lo, hi + 1.0)), hi);
        } else {
            const double sigma = relative ? m.sigma[k] * (hi - lo) : m.sigma[k];
            v = roundTo(truncatedNormal(rng_, parent[k].number, sigma, lo, hi), scenario_.digits);
        }
        c[k] = Value::of(std::clamp(v, lo, hi));
    }
    return c;
}

bool IteratedRace::similar(const Configuration& a, const Configuration& b) const {
    const auto& ps = space_.parameters();
    const double threshold = std::pow(10.0, -scenario_.digits);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (a[i].isNa() != b[i].isNa()) {
            return false;
        }
        if (a[i].isNa()) {
            continue;
        }
        if (!ps[i].isNumeric()) {
            if (a[i].text != b[i].text) {
                return false;
            }
            continue;
        }
        const double range =
            space_.upperBound(static_cast<int>(i), a) - space_.lowerBound(static_cast<int>(i), a);
        if (std::abs(a[i].number - b[i].number) > threshold * (range > 0.0 ? range : 1.0)) {
            return false;
        }
    }
    return true;
}

int IteratedRace::addConfiguration(Configuration c, int parent) {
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
    if (logPath_.empty()) {
        return;
    }
    // Append what this step added and flush it: from then on a killed process loses none of it.
    if (logged_ < experiments_.size()) {
        if (log_ == nullptr && (log_ = std::fopen(logPath_.c_str(), "a")) == nullptr) {
            throw std::runtime_error(logPath_ + ": cannot be written");
        }
        for (; logged_ < experiments_.size(); ++logged_) {
            const Experiment& x = experiments_[logged_];
            // The switches of a configuration go with its first experiment only: formatting them for every
            // one would cost more than the rest of the tuner's work.
            std::string switches;
            if (x.configuration > switchesLogged_) {
                switchesLogged_ = x.configuration;
                switches = ", \"switches\": " +
                           nlohmann::json(space_.commandLine(
                                              configurations_[static_cast<std::size_t>(x.configuration - 1)],
                                              scenario_.digits))
                               .dump();
            }
            std::fprintf(log_,
                         "{\"configuration\": %d, \"entry\": %d, \"instance\": %d, \"seed\": %llu, \"cost\": "
                         "%.17g%s}\n",
                         x.configuration, x.entry, x.instance, static_cast<unsigned long long>(x.seed),
                         x.cost, switches.c_str());
        }
        std::fflush(log_);
    }
    // Reaching the disk (against a power cut) is asked for at most once a second, and at the end: a sync
    // per race step would cost more than the race.
    const bool durable = step == 0 || now() - lastSync_ >= 1.0;
    if (durable && log_ != nullptr) {
        fsync(fileno(log_));
    }
    // The checkpoint: how far the run got (the log is the state). After every race step it is
    // overwritten in place by one write of a fixed-size record, which a kill cannot cut in two; at the
    // end it is replaced, durably, with the final elites.
    nlohmann::json checkpoint = {{"format", "dtf-tuning-checkpoint"},
                                 {"version", 1},
                                 {"experiments", logged_},
                                 {"iteration", iteration},
                                 {"raceStep", step},
                                 {"seed", scenario_.seed},
                                 {"budget", scenario_.maxExperiments}};
    const std::string path = logPath_ + ".checkpoint";
    if (step == 0) {
        for (int e : elites_) {
            checkpoint["elites"].push_back(
                {{"id", e},
                 {"commandLine",
                  space_.commandLine(configurations_[static_cast<std::size_t>(e - 1)], scenario_.digits)}});
        }
        if (checkpoint_ >= 0) {
            close(checkpoint_);
            checkpoint_ = -1;
        }
        sim::AtomicFile::writeAll(path, checkpoint.dump() + "\n");
        if (log_ != nullptr) {
            std::fclose(log_);
            log_ = nullptr;
        }
        lastSync_ = now();
        return;
    }
    constexpr std::size_t kRecord = 256;
    std::string record = checkpoint.dump();
    record.resize(kRecord - 1, ' ');
    record += '\n';
    if (checkpoint_ < 0) {
        sim::AtomicFile::writeAll(path, record); // created complete, then overwritten in place
        checkpoint_ = open(path.c_str(), O_WRONLY | O_CLOEXEC);
    }
    if (checkpoint_ < 0 ||
        pwrite(checkpoint_, record.data(), record.size(), 0) != static_cast<ssize_t>(record.size())) {
        throw std::runtime_error(path + ": cannot be written");
    }
    if (durable) {
        fsync(checkpoint_);
        lastSync_ = now();
    }
}

std::vector<Experiment> IteratedRace::readLog(const std::string& path) {
    std::vector<Experiment> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) {
            continue;
        }
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(line);
        } catch (const nlohmann::json::exception&) {
            break; // a line cut short by a kill: the log ends before it
        }
        out.push_back({j.at("configuration").get<int>(), j.at("entry").get<int>(),
                       j.at("instance").get<int>(), j.at("seed").get<std::uint64_t>(),
                       j.at("cost").get<double>()});
    }
    return out;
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
    extendEntries(nextEntry_ + budget / std::max(1, minimumSurvivors_) + 64);
    if (iteration > 1 && scenario_.elitist) {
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
        if (past && static_cast<int>(alive.size()) <= minimumSurvivors_) {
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
        parallelFor(requests.size(), threads, [&](std::size_t n) {
            const ExperimentRequest& r = requests[n];
            costs[n] = target(*r.configuration, r.configurationId, r.instance, r.seed);
        });
        return costs;
    }));
}

TuningResult IteratedRace::run(const BatchTargetFunction& target) {
    startSeconds_ = now();
    const long long budget = scenario_.maxExperiments;
    if (budget < minimumBudget()) {
        throw std::invalid_argument("maxExperiments = " + std::to_string(budget) + " is too small: with " +
                                    std::to_string(freeParameters_) +
                                    " free parameters irace needs at least " +
                                    std::to_string(minimumBudget()));
    }
    if (!logPath_.empty()) { // resume: what the log holds is replayed, not run again
        const std::vector<Experiment> old = readLog(logPath_);
        for (const Experiment& x : old) {
            known_[{x.configuration, x.entry}] = x.cost;
            switchesLogged_ = std::max(switchesLogged_, x.configuration);
        }
        // Keep exactly the complete records (a kill may have cut the last line short).
        std::string kept;
        {
            std::ifstream in(logPath_);
            std::string line;
            std::size_t n = 0;
            while (n < old.size() && std::getline(in, line)) {
                if (!line.empty()) {
                    kept += line + "\n";
                    ++n;
                }
            }
        }
        sim::AtomicFile::writeAll(logPath_, kept);
        logged_ = old.size();
    }
    extendEntries((budget + minimumSurvivors_ - 1) / minimumSurvivors_);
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
        const long long bj = remaining / (iterations - j + 1);
        const int nElite = static_cast<int>(elites_.size());
        const int nj = configurationsFor(j, bj, nextEntry_, nElite);
        if (nj <= minimumSurvivors_ || (j >= 2 && nj <= nElite)) {
            break;
        }
        if (scenario_.elitist && j >= 2 &&
            static_cast<long long>(nj - nElite) * muPrime_ +
                    static_cast<long long>(nElite) * std::min(scenario_.elitistNewInstances, muPrime_) >
                bj) {
            break;
        }
        if (!scenario_.elitist && static_cast<long long>(nj) * muPrime_ > bj) {
            break;
        }
        // New configurations: uniform in iteration 1; later from the elites' models, parents chosen by rank.
        std::vector<int> raceIds = elites_;
        const int newCount = nj - nElite;
        if (j == 1) {
            for (int k = 0; k < newCount; ++k) {
                raceIds.push_back(addConfiguration(sampleUniform(), 0));
            }
        } else {
            updateModels(j, newCount);
            const auto sampleAll = [&] {
                std::vector<Configuration> out;
                std::vector<int> parents;
                const double total = nElite * (nElite + 1) / 2.0;
                for (int k = 0; k < newCount; ++k) {
                    double u = rng_.uniform() * total, acc = 0.0;
                    int parent = elites_.back();
                    for (int r = 0; r < nElite; ++r) {
                        acc += nElite - r;
                        if (u < acc) {
                            parent = elites_[static_cast<std::size_t>(r)];
                            break;
                        }
                    }
                    out.push_back(sampleFrom(parent));
                    parents.push_back(parent);
                }
                return std::make_pair(out, parents);
            };
            auto [fresh, parents] = sampleAll();
            if (scenario_.softRestart) {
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
                        if (similar(*all[a], *all[b])) {
                            involved.push_back(owner[a]);
                            involved.push_back(owner[b]);
                        }
                    }
                }
                if (!involved.empty()) {
                    std::sort(involved.begin(), involved.end());
                    involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
                    const double d = freeParameters_;
                    for (int e : involved) {
                        Model& m = models_.at(e);
                        for (std::size_t i = 0; i < m.probabilities.size(); ++i) {
                            auto& prob = m.probabilities[i];
                            if (!prob.empty()) {
                                const double top = *std::max_element(prob.begin(), prob.end());
                                double sum = 0.0;
                                for (double& v : prob) {
                                    v = 0.9 * v + 0.1 * top;
                                    sum += v;
                                }
                                for (double& v : prob) {
                                    v /= sum;
                                }
                            } else {
                                m.sigma[i] = std::min(m.sigma[i] * std::pow(newCount, 2.0 / d),
                                                      m.sigmaInitial[i] * std::pow(1.0 / newCount, 1.0 / d));
                            }
                        }
                    }
                    std::tie(fresh, parents) = sampleAll();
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
        // The elites: the best min(alive, N^min), duplicates dropped (the lowest id kept).
        std::vector<int> elites;
        for (int id : ranked) {
            const bool duplicate = std::any_of(elites.begin(), elites.end(), [&](int e) {
                return configurations_[static_cast<std::size_t>(e - 1)] ==
                       configurations_[static_cast<std::size_t>(id - 1)];
            });
            if (!duplicate && static_cast<int>(elites.size()) < minimumSurvivors_) {
                elites.push_back(id);
            }
        }
        if (j == 1) {
            for (int e : elites) {
                models_[e] = initialModel();
            }
        }
        elites_ = elites;
        completed = j;
    }
    commitStep(completed, 0); // the final checkpoint, whatever the time since the last
    TuningResult out;
    out.elites = elites_;
    out.configurations = configurations_;
    out.experiments = experiments_;
    out.used = used_;
    out.iterations = completed;
    out.cancelled = cancelled_;
    return out;
}

} // namespace dtf::core::tuning
