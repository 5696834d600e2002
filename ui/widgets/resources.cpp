// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/resources.hpp"

#include <QtGlobal>

static void hc_init_resources() { Q_INIT_RESOURCE(hydrocast); }

namespace hydrocast::ui {
void init_resources() { hc_init_resources(); }
}  // namespace hydrocast::ui
