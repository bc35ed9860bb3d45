#include "storage/Sha256.h"

#include <QFile>

#include <openssl/evp.h>

#include <stdexcept>

namespace hc::storage {

struct Sha256::State {
    EVP_MD_CTX* ctx = nullptr;
    ~State() { EVP_MD_CTX_free(ctx); }
};

Sha256::Sha256() : m_state(std::make_unique<State>())
{
    m_state->ctx = EVP_MD_CTX_new();
    if (!m_state->ctx || EVP_DigestInit_ex(m_state->ctx, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("SHA-256 is not available from libcrypto");
}

Sha256::~Sha256() = default;

void Sha256::add(const char* data, qint64 size)
{
    if (size > 0)
        EVP_DigestUpdate(m_state->ctx, data, static_cast<std::size_t>(size));
}

QString Sha256::hex()
{
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    EVP_DigestFinal_ex(m_state->ctx, digest, &length);
    return QString::fromLatin1(QByteArray(reinterpret_cast<const char*>(digest), static_cast<qsizetype>(length)).toHex());
}

QString sha256OfFiles(const QStringList& paths)
{
    Sha256 hash;
    QByteArray block(1 << 20, Qt::Uninitialized);
    for (const QString& path : paths) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return {};
        for (;;) {
            const qint64 n = file.read(block.data(), block.size());
            if (n < 0)
                return {};
            if (n == 0)
                break;
            hash.add(block.constData(), n);
        }
    }
    return hash.hex();
}

} // namespace hc::storage
