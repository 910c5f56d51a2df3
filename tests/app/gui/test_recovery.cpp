// Crash recovery with a real process: an editor makes edits and is killed with SIGKILL; the
// next editor finds its journal and recovering gives back every edit made before the kill.

#include "mainwindow.h"
#include "testsupport.h"

#include "notation/lndfile.h"
#include "util/contenthash.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QUndoStack>

#include <cstdlib>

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
