// Crash recovery with a real process: an editor makes edits and is killed with SIGKILL; the
// next editor finds its journal and recovering gives back every edit made before the kill.

#include "mainwindow.h"
#include "testsupport.h"

#include "notation/lndfile.h"
#include "util/atomicfile.h"
#include "util/contenthash.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QThread>
#include <QUndoStack>

#include <cstdlib>
#include <memory>
#include <random>

TEST_CASE("after kill -9 the next start recovers every edit made before it", "[recovery]") {
    const QString journals = QString::fromStdString(kg::test::tempPath("journals"));
    QDir().mkpath(journals);
    setenv("KG_JOURNAL_DIR", journals.toLocal8Bit().constData(), 1);

    const QString saved = journals + QStringLiteral("/scores/dance.lnd");
    QDir().mkpath(journals + QStringLiteral("/scores"));
    for (int stopAt : {1, 17, 40, 12}) {
        // The last run saves the score first: its journal is then kept beside the score.
        const bool besideScore = stopAt == 12;
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        child.setProcessEnvironment(env);
        // It makes `stopAt` steps and then sits with the score open and unsaved: killing it
        // then is deterministic (a kill between an edit and its printed line would not be).
        QStringList arguments{QString::number(stopAt)};
        if (besideScore)
            arguments << saved;
        child.start(QStringLiteral(KG_JOURNAL_CHILD), arguments);
        REQUIRE(child.waitForStarted());
        // Read its steps until `stopAt`, then kill it.
        QString last;
        int reached = 0;
        while (reached < stopAt && child.waitForReadyRead(20000))
            while (child.canReadLine()) {
                const QStringList words = QString::fromUtf8(child.readLine()).trimmed().split(u' ');
                if (words.value(0) != QStringLiteral("step"))
                    continue;
                reached = words.value(1).toInt();
                last = words.value(2);
            }
        REQUIRE(reached >= stopAt);
        child.kill(); // SIGKILL
        REQUIRE(child.waitForFinished());
        kg::app::MainWindow window;
        const QStringList found = window.recoverableJournals();
        REQUIRE(found.size() == 1);
        if (besideScore)
            CHECK(found.front() == journals + QStringLiteral("/scores/.dance.lnd.journal"));
        else
            CHECK(QFileInfo(found.front()).absolutePath() == journals);
        REQUIRE(window.recoverJournal(found.front()));
        CHECK(QString::fromStdString(kg::core::contentHash(kg::core::scoreText(window.score()))) ==
              last);
        CHECK(window.recoverableJournals().isEmpty()); // recovered once, then gone
    }
    unsetenv("KG_JOURNAL_DIR");
}

namespace {

// What a child printed: the score's hash after each step (index = step), and the hashes the
// saved file had.
struct Printed {
    std::vector<QString> steps;
    std::vector<QString> saved;
};

void readLines(QProcess& child, Printed& printed) {
    while (child.canReadLine()) {
        const QStringList words = QString::fromUtf8(child.readLine()).trimmed().split(u' ');
        if (words.value(0) == QStringLiteral("step") &&
            words.value(1).toInt() == static_cast<int>(printed.steps.size()))
            printed.steps.push_back(words.value(2));
        else if (words.value(0) == QStringLiteral("saved"))
            printed.saved.push_back(words.value(2));
    }
}

QProcess* startChild(const QStringList& arguments) {
    auto* child = new QProcess;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    child->setProcessEnvironment(env);
    child->start(QStringLiteral(KG_JOURNAL_CHILD), arguments);
    return child;
}

} // namespace

TEST_CASE("killed at 20 random moments of a run, the next start recovers every edit completed "
          "before the kill and the saved score is whole",
          "[recovery]") {
    const QString journals = QString::fromStdString(kg::test::tempPath("journals-random"));
    QDir().mkpath(journals + QStringLiteral("/scores"));
    setenv("KG_JOURNAL_DIR", journals.toLocal8Bit().constData(), 1);
    constexpr int kSteps = 120;
    constexpr int kSaveEvery = 15;
    // The reference: the whole run (the child's edits are the same every time), its hashes.
    Printed reference;
    {
        std::unique_ptr<QProcess> child(startChild({QString::number(kSteps)}));
        REQUIRE(child->waitForStarted());
        while (static_cast<int>(reference.steps.size()) <= kSteps && child->waitForReadyRead(60000))
            readLines(*child, reference);
        REQUIRE(static_cast<int>(reference.steps.size()) == kSteps + 1);
        child->kill();
        child->waitForFinished();
        QDir(journals).removeRecursively();
        QDir().mkpath(journals + QStringLiteral("/scores"));
    }
    std::mt19937 random(20261220);
    int killedMidRun = 0;
    for (int round = 0; round < 20; ++round) {
        const bool saving = round % 2 == 1; // odd rounds save the score now and then
        const QString saved = journals + QStringLiteral("/scores/take%1.lnd").arg(round);
        QStringList arguments{QString::number(kSteps)};
        if (saving)
            arguments << saved << QString::number(kSaveEvery);
        std::unique_ptr<QProcess> child(startChild(arguments));
        REQUIRE(child->waitForStarted());
        // Kill it while it edits: once it has printed a random number of steps, after a random
        // moment more.
        const int target = std::uniform_int_distribution<int>(1, kSteps - 20)(random);
        Printed printed;
        while (static_cast<int>(printed.steps.size()) <= target && child->waitForReadyRead(60000))
            readLines(*child, printed);
        QThread::usleep(std::uniform_int_distribution<unsigned>(0, 20000)(random));
        child->kill(); // SIGKILL
        REQUIRE(child->waitForFinished());
        readLines(*child, printed); // what it printed before it died
        const int last = static_cast<int>(printed.steps.size()) - 1;
        REQUIRE(last >= target);
        killedMidRun += last < kSteps;
        for (int s = 0; s <= last; ++s)
            REQUIRE(printed.steps[static_cast<std::size_t>(s)] ==
                    reference.steps[static_cast<std::size_t>(s)]);
        // The journal holds every step it printed, and at most the one it was printing.
        kg::app::MainWindow window;
        const QStringList found = window.recoverableJournals();
        REQUIRE(found.size() == 1);
        REQUIRE(window.recoverJournal(found.front()));
        const QString recovered =
            QString::fromStdString(kg::core::contentHash(kg::core::scoreText(window.score())));
        const bool asPrinted = recovered == reference.steps[static_cast<std::size_t>(last)];
        const bool oneMore =
            last < kSteps && recovered == reference.steps[static_cast<std::size_t>(last) + 1];
        INFO("round " << round << ", killed after step " << last);
        CHECK((asPrinted || oneMore));
        if (saving) { // the file the user saved is one of its saves, whole
            const auto bytes = kg::core::readWholeFile(saved.toStdString());
            REQUIRE(bytes.ok());
            const QString hash = QString::fromStdString(kg::core::contentHash(*bytes));
            // A save the kill caught after its file was in place but before it was printed:
            // the file is the score of the step just printed (a save writes the score's text).
            const bool savingLast =
                last % kSaveEvery == 0 && hash == printed.steps[static_cast<std::size_t>(last)];
            CHECK((std::find(printed.saved.begin(), printed.saved.end(), hash) !=
                       printed.saved.end() ||
                   savingLast));
            CHECK(kg::core::loadScoreText(*bytes, saved.toStdString()).ok());
        }
        QDir(journals).removeRecursively();
        QDir().mkpath(journals + QStringLiteral("/scores"));
    }
    CHECK(killedMidRun == 20);
    unsetenv("KG_JOURNAL_DIR");
}
