#pragma once
// Crash recovery: every score's edits are journalled (ScoreDocument); after a crash the next
// start finds the journals whose editor no longer runs and makes their edits again. Journals
// live in journalDirectory() and, for saved scores, beside the score (".NAME.lnd.journal"),
// pointed to from the journal folder by a "-at" file.

#include "notation/editjournal.h"

#include <QString>
#include <QStringList>

#include <functional>

namespace kg::widgets {

class ScoreDocument;

// $KG_JOURNAL_DIR, else the application's data folder + "/journals".
QString journalDirectory();

// The journals in `folder` and those its "-at" files point to, whose editor is no longer
// running (another process, not this one). Stale "-at" files (their journal gone) are removed.
QStringList recoverableJournals(const QString& folder);

// Opens the motion a journal's score was made from; false when it cannot (having said why).
using SourceOpener = std::function<bool(const core::Score& score, const QString& scorePath)>;

struct Recovered {
    int made = 0;       // edits made again
    int journalled = 0; // edits the journal held up to its undo index (made == journalled: all)
};

// Recovers the journal at `path` into `document`: its motion opened by `openSource`, its score
// adopted, every edit up to its undo index made again (the journal is then consumed: the
// document keeps its own). Fails, keeping the journal, when nothing could be recovered.
core::Result<Recovered> recoverJournal(const QString& path, ScoreDocument& document,
                                       const SourceOpener& openSource);

} // namespace kg::widgets
