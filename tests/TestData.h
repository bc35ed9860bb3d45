#pragma once

#include "model/Kinematics.h"
#include "storage/ParameterFile.h"

#include <QString>
#include <QTest>

/// Reference data of ../shared/reference, copied into tests/data/reference.
inline QString referencePath(const char* name)
{
    return QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/") + QLatin1StringView(name);
}

/// The paper's virtual prototype (truth-paper.json) as a machine.
inline hc::model::Machine paperTruth()
{
    const auto content = hc::storage::readParameterFile(referencePath("truth-paper.json"));
    if (!content)
        qFatal("cannot read truth-paper.json: %s", qPrintable(content.error().toString()));
    return {hc::model::MachineGeometry{}, content->values};
}
