// SPDX-License-Identifier: GPL-3.0-or-later
// Makes the resources compiled into hc_ui (icons) available.
#pragma once
namespace hydrocast::ui {
void init_resources();
}
