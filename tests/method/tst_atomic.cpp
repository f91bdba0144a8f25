// SPDX-License-Identifier: Apache-2.0
// Crash-safe file writes: replace, failure cleanup, SIGKILL in the middle, stale temporaries.
#include "method/AtomicFile.h"

#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace snapid;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> entriesOf(const fs::path& directory) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// A pid that certainly belonged to a process that has exited.
pid_t deadPid() {
    const pid_t child = fork();
    if (child == 0) _exit(0);
    waitpid(child, nullptr, 0);
    return child;
}

} // namespace

class TestAtomic : public QObject {
    Q_OBJECT
private slots:
    void writesThenReplacesAndLeavesNoTemporary() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "model.json";
        writeFileAtomically(file, "first");
        QCOMPARE(readAll(file), std::string("first"));
        writeFileAtomically(file, "second, longer");
        QCOMPARE(readAll(file), std::string("second, longer"));
        writeFileAtomically(file, "");
        QCOMPARE(fs::file_size(file), uintmax_t(0));
        QCOMPARE(entriesOf(file.parent_path()), std::vector<std::string>{"model.json"});
    }

    void keepsThePermissionsOfTheReplacedFile() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "secret.txt";
        writeFileAtomically(file, "a");
        ::chmod(file.c_str(), 0600);
        writeFileAtomically(file, "b");
        struct stat info {};
        QCOMPARE(::stat(file.c_str(), &info), 0);
        QCOMPARE(int(info.st_mode & 0777), 0600);
    }

    void missingFolderThrowsNamingTheFile() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "no-such-folder" / "x.json";
        try {
            writeFileAtomically(file, "content");
            QFAIL("expected an exception");
        } catch (const std::runtime_error& error) {
            QVERIFY2(std::string(error.what()).find(file.string()) != std::string::npos, error.what());
            QVERIFY2(std::string(error.what()).find("No such file or directory") != std::string::npos, error.what());
        }
        QVERIFY(entriesOf(dir.path().toStdString()).empty());
    }

    void failedRenameRemovesTheTemporary() {
        QTemporaryDir dir;
        const fs::path target = fs::path(dir.path().toStdString()) / "taken";
        fs::create_directory(target); // rename(file, directory) fails with EISDIR
        try {
            writeFileAtomically(target, "content");
            QFAIL("expected an exception");
        } catch (const std::runtime_error& error) {
            QVERIFY2(std::string(error.what()).find(target.string()) != std::string::npos, error.what());
        }
        QCOMPARE(entriesOf(target.parent_path()), std::vector<std::string>{"taken"});
    }

    void failedWriteRemovesTheTemporaryAndKeepsTheOldFile() {
        // A file-size limit makes write() fail half-way (EFBIG), in a child so the limit stays there.
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "big.csv";
        writeFileAtomically(file, "old content");
        const pid_t child = fork();
        if (child == 0) {
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{4096, 4096};
            setrlimit(RLIMIT_FSIZE, &limit);
            try {
                writeFileAtomically(file, std::string(1 << 20, 'x'));
            } catch (const std::runtime_error& error) {
                const std::string what = error.what();
                _exit(what.find(file.string()) != std::string::npos && what.find("too large") != std::string::npos ? 10 : 11);
            }
            _exit(12);
        }
        int status = 0;
        waitpid(child, &status, 0);
        QVERIFY(WIFEXITED(status));
        QCOMPARE(WEXITSTATUS(status), 10); // threw, naming the file and the reason
        QCOMPARE(readAll(file), std::string("old content"));
        QCOMPARE(entriesOf(file.parent_path()), std::vector<std::string>{"big.csv"});
    }

    void killedWriterLeavesTheOldOrTheNewFile() {
        // Two contents that differ in every byte and in length: any mix or truncation shows.
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "data.bin";
        const std::string contentA(6 << 20, 'A');
        const std::string contentB((5 << 20) + 123, 'B');
        writeFileAtomically(file, contentA);
        std::string current = contentA;
        int sawOld = 0, sawNew = 0;
        const int delaysMs[] = {0, 1, 2, 3, 5, 8, 12, 20, 30, 50, 80, 2000};
        for (int delayMs : delaysMs) {
            const std::string& next = current == contentA ? contentB : contentA;
            const pid_t child = fork();
            if (child == 0) {
                writeFileAtomically(file, next);
                _exit(0);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
            kill(child, SIGKILL);
            waitpid(child, nullptr, 0);
            const std::string seen = readAll(file);
            QVERIFY2(seen == current || seen == next,
                     qPrintable(QString("after %1 ms: %2 bytes, neither old nor new").arg(delayMs).arg(seen.size())));
            (seen == current ? sawOld : sawNew) += 1;
            current = seen;
        }
        qInfo("kills left the old file %d times, the new one %d times", sawOld, sawNew);
        QVERIFY(sawNew >= 1); // the 2 s run always completes
        // Killed writers may leave hidden temporaries; the next cleanup removes them all.
        removeStaleTemporaries(file.parent_path());
        QCOMPARE(entriesOf(file.parent_path()), std::vector<std::string>{"data.bin"});
    }

    void staleTemporariesOfDeadProcessesAreRemoved() {
        QTemporaryDir dir;
        const fs::path folder = dir.path().toStdString();
        const pid_t dead = deadPid();
        const std::string deadFile = ".a.csv.snapid-tmp-" + std::to_string(dead) + "-0-deadbeef";
        const std::string deadFolder = ".ds.snapid-tmp-" + std::to_string(dead) + "-3-cafe";
        const std::string mine = ".b.csv.snapid-tmp-" + std::to_string(getpid()) + "-1-0";
        const std::string parents = ".c.csv.snapid-tmp-" + std::to_string(getppid()) + "-1-0";
        const std::string notATemporary = "x.snapid-tmp-" + std::to_string(dead) + "-1-0";
        for (const auto& name : {deadFile, mine, parents, notATemporary}) std::ofstream(folder / name) << "x";
        fs::create_directories(folder / deadFolder / "trials");
        std::ofstream(folder / deadFolder / "trials" / "p1_assembly.csv") << "t";

        QCOMPARE(removeStaleTemporaries(folder), 2);
        std::vector<std::string> expected{mine, parents, notATemporary};
        std::sort(expected.begin(), expected.end());
        QCOMPARE(entriesOf(folder), expected);
    }

    void temporarySiblingsAreHiddenUniqueAndBesideTheTarget() {
        const fs::path target = "/some/folder/dataset.json";
        const fs::path a = temporarySiblingPath(target);
        const fs::path b = temporarySiblingPath(target);
        QVERIFY(a != b);
        QCOMPARE(a.parent_path(), target.parent_path());
        QVERIFY(a.filename().string().starts_with(".dataset.json.snapid-tmp-" + std::to_string(getpid()) + "-"));
        // A folder given with a trailing slash gets a sibling, not a child.
        QCOMPARE(temporarySiblingPath("/data/campaign/").parent_path(), fs::path("/data"));
    }

    void exchangeSwapsTwoFolders() {
        QTemporaryDir dir;
        const fs::path a = fs::path(dir.path().toStdString()) / "a";
        const fs::path b = fs::path(dir.path().toStdString()) / "b";
        fs::create_directories(a);
        fs::create_directories(b);
        std::ofstream(a / "which") << "a";
        std::ofstream(b / "which") << "b";
        QVERIFY(exchangePaths(a, b)); // ext4, tmpfs, btrfs and xfs all support RENAME_EXCHANGE
        QCOMPARE(readAll(a / "which"), std::string("b"));
        QCOMPARE(readAll(b / "which"), std::string("a"));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, exchangePaths(a, a.parent_path() / "missing"));
    }

    void syncDirectoryNamesAMissingFolder() {
        try {
            syncDirectory("/nonexistent/snapid/folder");
            QFAIL("expected an exception");
        } catch (const std::runtime_error& error) {
            QVERIFY2(std::string(error.what()).find("/nonexistent/snapid/folder") != std::string::npos, error.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestAtomic)
#include "tst_atomic.moc"
