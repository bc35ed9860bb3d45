#pragma once

#include "cli/Commands.h"

namespace hc::app {

/// `report --calibration ID --out R.pdf [--db DB] [--language L]`: the complete PDF report of a
/// stored calibration, drawn offscreen.
cli::CommandInfo reportCommand();

} // namespace hc::app
