// SPDX-License-Identifier: GPL-3.0-or-later
// JSON form of an Mlp (the "model file" network part), see docs/nn.md:
//   {"format": "hydrocast.mlp", "version": 1, "inputs": 5, "hidden": [12],
//    "outputs": 1, "hidden_activation": "sigmoid", "output_activation": "linear",
//    "dropout": [0.0],
//    "layers": [{"weights": [[w00, w01, ...], ...], "bias": [b0, ...]}, ...]}
// "weights" of layer l holds one array per unit (row i of W_l, one number per
// input), so a file reads like the paper's "weights and biases". Numbers are
// written in shortest round-trip form: loading gives the same bits back.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "nn/mlp.hpp"

namespace hydrocast::nn {

nlohmann::json to_json(const Mlp& net);

/// Throws ModelError whose message begins with the path of the offending
/// field ("layers[0].weights[3]: expected 5 numbers, got 4", "inputs: missing
/// key", "layers[1].bias[2]: not a finite number").
Mlp mlp_from_json(const nlohmann::json& j);

}  // namespace hydrocast::nn
