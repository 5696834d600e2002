// Makes the resources compiled into hc_ui (icons) available.
#pragma once
namespace hydrocast::ui {
void init_resources();
}
