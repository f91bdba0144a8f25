// SPDX-License-Identifier: Apache-2.0
// SHA-256 against digests computed with coreutils `sha256sum` (see each vector's comment).
#include "method/Sha256.h"

#include <QTest>

#include <string>

using namespace snapid;

namespace {

// printf '' | sha256sum, printf 'abc' | sha256sum, ... (coreutils 9.1)
const char* const kEmpty = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";
const char* const kAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
const char* const k448Bit = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";
const char* const k896Bit = "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1";
const char* const kMillionA = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";
// python3 -c "import sys; sys.stdout.buffer.write(bytes(range(256))*4)" | sha256sum
const char* const kAllBytesFourTimes = "785b0751fc2c53dc14a4ce3d800e69ef9ce1009eb327ccf458afe09c242c26c9";

const std::string k448BitMessage = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
const std::string k896BitMessage =
    "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
    "mnopqrstnopqrstu";

std::string allBytesFourTimes() {
    std::string bytes;
    for (int repeat = 0; repeat < 4; ++repeat)
        for (int b = 0; b < 256; ++b) bytes.push_back(char(b));
    return bytes;
}

} // namespace

class TestSha256 : public QObject {
    Q_OBJECT
private slots:
    void knownVectors_data() {
        QTest::addColumn<QByteArray>("message");
        QTest::addColumn<QString>("digest");
        QTest::newRow("empty") << QByteArray() << kEmpty;
        QTest::newRow("abc") << QByteArray("abc") << kAbc;
        QTest::newRow("448-bit") << QByteArray::fromStdString(k448BitMessage) << k448Bit;
        QTest::newRow("896-bit") << QByteArray::fromStdString(k896BitMessage) << k896Bit;
        QTest::newRow("all byte values") << QByteArray::fromStdString(allBytesFourTimes())
                                         << kAllBytesFourTimes;
        // Lengths around the padding boundary (55/56 bytes: the length fits or needs a new
        // block; 64: exactly one block), each `python3 -c "print('a'*N, end='')" | sha256sum`.
        QTest::newRow("a x55") << QByteArray(55, 'a')
                               << "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318";
        QTest::newRow("a x56") << QByteArray(56, 'a')
                               << "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a";
        QTest::newRow("a x63") << QByteArray(63, 'a')
                               << "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34";
        QTest::newRow("a x64") << QByteArray(64, 'a')
                               << "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb";
        QTest::newRow("a x65") << QByteArray(65, 'a')
                               << "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0";
        QTest::newRow("a x119") << QByteArray(119, 'a')
                                << "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb";
        QTest::newRow("a x120") << QByteArray(120, 'a')
                                << "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c";
        QTest::newRow("a x128") << QByteArray(128, 'a')
                                << "6836cf13bac400e9105071cd6af47084dfacad4e5e302c94bfed24e013afb73e";
    }
    void knownVectors() {
        QFETCH(QByteArray, message);
        QFETCH(QString, digest);
        QCOMPARE(QString::fromStdString(sha256Hex(message.toStdString())), digest);
    }

    void millionA() {
        QCOMPARE(QString::fromStdString(sha256Hex(std::string(1000000, 'a'))), QString(kMillionA));
    }

    void millionAInUnevenChunks() {
        // Chunk sizes that straddle the 64-byte block in every way.
        for (size_t chunk : {size_t(1), size_t(7), size_t(63), size_t(64), size_t(65), size_t(1000), size_t(4096)}) {
            Sha256 sha;
            const std::string piece(chunk, 'a');
            size_t fed = 0;
            while (fed + chunk <= 1000000) {
                sha.update(piece);
                fed += chunk;
            }
            sha.update(std::string(1000000 - fed, 'a'));
            QVERIFY2(sha.hexDigest() == kMillionA, qPrintable(QString("chunk %1").arg(chunk)));
        }
    }

    void everySplitOfA448BitMessage() {
        for (size_t split = 0; split <= k448BitMessage.size(); ++split) {
            Sha256 sha;
            sha.update(std::string_view(k448BitMessage).substr(0, split));
            sha.update(k448BitMessage.data() + split, k448BitMessage.size() - split);
            QVERIFY2(sha.hexDigest() == k448Bit, qPrintable(QString("split at %1").arg(split)));
        }
    }

    void threeWaySplitsOfAllBytes() {
        const std::string bytes = allBytesFourTimes();
        for (size_t first = 0; first < bytes.size(); first += 37)
            for (size_t second = first; second < bytes.size(); second += 101) {
                Sha256 sha;
                sha.update(bytes.data(), first);
                sha.update(std::string_view(bytes).substr(first, second - first));
                sha.update(std::string_view(bytes).substr(second));
                QVERIFY2(sha.hexDigest() == kAllBytesFourTimes,
                         qPrintable(QString("splits %1, %2").arg(first).arg(second)));
            }
    }

    void emptyUpdatesChangeNothing() {
        Sha256 sha;
        sha.update("");
        sha.update("ab");
        sha.update(nullptr, 0);
        sha.update("c");
        QCOMPARE(QString::fromStdString(sha.hexDigest()), QString(kAbc));
    }

    void finishedObjectRefusesMoreInput() {
        Sha256 sha;
        sha.update("abc");
        QCOMPARE(QString::fromStdString(sha.hexDigest()), QString(kAbc));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, sha.update("more"));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, sha.hexDigest());
    }
};

QTEST_APPLESS_MAIN(TestSha256)
#include "tst_sha256.moc"
