// SPDX-License-Identifier: Apache-2.0
// Reading a model file that is not a document: a syntax error, an overflowing number, nesting past
// the limit and a missing file are each refused naming the file (and the line and column).
#include "ModelFormatFixtures.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace snapid;
using namespace snapid::modelformat_test;
using nlohmann::json;

class TestModelFormatRead : public QObject {
    Q_OBJECT
private slots:
    void syntaxErrorNamesFileAndLine() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("broken.json").toStdString();
        saveModel(makeModel(), file);
        std::string text = readAll(file);
        // Line 3 (1-based) becomes ` "metadata": {,`: a stray comma after the brace.
        const size_t line3 = text.find('\n', text.find('\n') + 1) + 1;
        QVERIFY(text.compare(line3, 13, " \"metadata\": ") == 0);
        text.insert(text.find('{', line3) + 1, ",");
        writeText(file, text);
        const std::string message = dataErrorOf([&] { loadModel(file); });
        QVERIFY2(message.starts_with(file + ":3:15: JSON syntax error"),
                 message.c_str());
    }

    void overflowingNumberIsRefusedOnLoad() {
        QTemporaryDir dir;
        const std::string file = dir.filePath("inf.json").toStdString();
        json document = modelToJson(makeModel());
        document["settings"]["rate_hz"] = 12345.5; // a unique token to replace
        std::string text = document.dump(1);
        const size_t at = text.find("12345.5");
        const size_t line = 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        text.replace(at, 7, "1e999");
        writeText(file, text);
        const std::string message = dataErrorOf([&] { loadModel(file); });
        QVERIFY2(message.starts_with(file + ":" + std::to_string(line) + ":"), message.c_str());
        QVERIFY2(message.find("number overflow parsing '1e999'") != std::string::npos, message.c_str());
    }

    void missingFileIsNamed() {
        const std::string message = dataErrorOf([] { loadModel("/nonexistent/model.json"); });
        QCOMPARE(QString::fromStdString(message),
                 QStringLiteral("/nonexistent/model.json: cannot open the model file"));
    }

    // The fuzz regression input nesting one level past the limit: refused naming file and position.
    void deepNestingIsRefusedNamingTheFile() {
        const std::string file = SNAPID_FUZZ_REGRESSIONS "/json/deep-65.json";
        QCOMPARE(dataErrorOf([&] { loadModel(file); }), file + ":1:82: JSON nesting deeper than 64 levels");
    }
};

QTEST_APPLESS_MAIN(TestModelFormatRead)
#include "tst_modelformat_read.moc"
