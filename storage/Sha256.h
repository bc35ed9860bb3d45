#pragma once

// SHA-256 by OpenSSL's libcrypto (its SHA extensions: ~1.5 GB/s here against ~0.25 GB/s for
// QCryptographicHash), for the checksums that identify stored files. A one-hour machine log at
// 1 kHz is 600 MB: hashed by Qt it doubled the assembly's time.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <memory>

namespace hc::storage {

/// An incremental SHA-256.
class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;

    void add(const char* data, qint64 size);
    void add(const QByteArray& bytes) { add(bytes.constData(), bytes.size()); }
    /// The digest in lower-case hex; the hash is finished (add no more).
    QString hex();

private:
    struct State;
    std::unique_ptr<State> m_state;
};

/// The SHA-256 (hex) of the files' bytes one after another as one stream, read in blocks;
/// empty when a file cannot be opened or read.
QString sha256OfFiles(const QStringList& paths);

} // namespace hc::storage
