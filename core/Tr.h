#pragma once

#include <QCoreApplication>

namespace hc::core {

/// The translation context of the core layer's messages (Qt Creator's one `Tr` per module):
/// `Tr::tr("…")`.
struct Tr {
    Q_DECLARE_TR_FUNCTIONS(hc::core)
};

} // namespace hc::core
