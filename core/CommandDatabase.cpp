#include "core/CommandDatabase.h"

namespace hc::core {

std::expected<storage::Database, storage::StorageError> openCommandDatabase(const std::optional<QString>& location, DatabaseCreation creation)
{
    const bool explicitLocation = location.has_value() || !qEnvironmentVariableIsEmpty("HYBRIDCAL_DB");
    storage::Database::Options options;
    options.createIfMissing = creation == DatabaseCreation::MayCreate || !explicitLocation;
    return storage::Database::open(location.value_or(storage::Database::defaultLocation()), options);
}

} // namespace hc::core
