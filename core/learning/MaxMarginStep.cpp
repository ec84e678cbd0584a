// SPDX-FileCopyrightText: 2026 DTF Studio developers
// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/learning/MaxMarginStep.h"

#include <libsvm/svm.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace dtf::core {

namespace {
void quiet(const char*) {
}
} // namespace

MaxMarginResult maxMarginStep(std::span<const double> expert,
                              const std::vector<std::vector<double>>& policies) {
    if (policies.empty()) {
        throw std::invalid_argument("max-margin step: needs at least one earlier policy");
    }
    const std::size_t dims = expert.size();
    for (const auto& p : policies) {
        if (p.size() != dims) {
            throw std::invalid_argument("max-margin step: feature vectors of different lengths");
        }
    }
    static std::once_flag silenced;
    std::call_once(silenced, [] { svm_set_print_string_function(&quiet); });

    // libsvm wants sparse rows ending in index -1; every feature is given (dense), indices from 1.
    const std::size_t rows = policies.size() + 1;
    std::vector<std::vector<svm_node>> nodes(rows);
    std::vector<svm_node*> x(rows);
    std::vector<double> y(rows);
    for (std::size_t r = 0; r < rows; ++r) {
        const std::span<const double> v = r == 0 ? expert : std::span<const double>(policies[r - 1]);
        for (std::size_t k = 0; k < dims; ++k) {
            nodes[r].push_back({static_cast<int>(k) + 1, v[k]});
        }
        nodes[r].push_back({-1, 0.0});
        x[r] = nodes[r].data();
        y[r] = r == 0 ? 1.0 : -1.0;
    }
    svm_problem problem{static_cast<int>(rows), y.data(), x.data()};
    // Class-balanced weights, as scikit-learn's class_weight="balanced": n / (classes * n_class).
    int labels[2] = {1, -1};
    double weights[2] = {static_cast<double>(rows) / 2.0,
                         static_cast<double>(rows) / (2.0 * static_cast<double>(policies.size()))};
    svm_parameter parameter{};
    parameter.svm_type = C_SVC;
    parameter.kernel_type = LINEAR;
    parameter.C = 1.0;
    parameter.eps = 1e-6; // tighter than libsvm's 1e-3: the weights are the result, not a classification
    parameter.cache_size = 16;
    parameter.shrinking = 1;
    parameter.nr_weight = 2;
    parameter.weight_label = labels;
    parameter.weight = weights;
    if (const char* problemText = svm_check_parameter(&problem, &parameter)) {
        throw std::logic_error(std::string("max-margin step: ") + problemText);
    }
    std::unique_ptr<svm_model, void (*)(svm_model*)> model(
        svm_train(&problem, &parameter), [](svm_model* m) { svm_free_and_destroy_model(&m); });
    // w = sum_i coef_i SV_i; libsvm's decision value is positive for its first label.
    std::vector<double> w(dims, 0.0);
    for (int i = 0; i < model->l; ++i) {
        for (const svm_node* n = model->SV[i]; n->index != -1; ++n) {
            w[static_cast<std::size_t>(n->index - 1)] += model->sv_coef[0][i] * n->value;
        }
    }
    if (model->label[0] != 1) {
        for (double& v : w) {
            v = -v;
        }
    }
    double norm = 0.0;
    for (double v : w) {
        norm += v * v;
    }
    norm = std::sqrt(norm);
    MaxMarginResult out;
    out.supportVectors = model->l;
    out.weights = w;
    if (norm > 0.0) {
        for (double& v : out.weights) {
            v /= norm;
        }
    }
    out.margin = std::numeric_limits<double>::infinity();
    for (const auto& p : policies) {
        double t = 0.0;
        for (std::size_t k = 0; k < dims; ++k) {
            t += out.weights[k] * (expert[k] - p[k]);
        }
        out.margin = std::min(out.margin, t);
    }
    return out;
}

} // namespace dtf::core
