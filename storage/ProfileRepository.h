#pragma once

#include "storage/Records.h"
#include "storage/StorageError.h"

#include <QList>

#include <expected>

namespace hc::storage {

class Database;

/// Machine profiles: nominal geometry, limits and ball-bar instrument, unique by name.
class ProfileRepository final {
public:
    enum class Removal { RefuseWhileUsed, Cascade };

    explicit ProfileRepository(Database& db) : m_db(db) {}

    std::expected<QList<MachineProfile>, StorageError> list();
    std::expected<MachineProfile, StorageError> get(qint64 id);
    std::expected<MachineProfile, StorageError> findByName(const QString& name);
    /// Store a new profile; returns its id.
    std::expected<qint64, StorageError> add(const MachineProfile& profile);
    /// Overwrite the stored profile `profile.id` (name, geometry, instrument, notes).
    std::expected<void, StorageError> update(const MachineProfile& profile);
    /// Copy profile `id` under `newName`; returns the new id.
    std::expected<qint64, StorageError> duplicate(qint64 id, const QString& newName);
    /// Delete a profile. Refused while sessions or circular tests refer to it, unless `Cascade`
    /// (then they go too, with their measurements and calibrations, in one transaction).
    std::expected<void, StorageError> remove(qint64 id, Removal removal = Removal::RefuseWhileUsed);

private:
    Database& m_db;
};

} // namespace hc::storage
