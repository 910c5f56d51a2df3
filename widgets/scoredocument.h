#pragma once
// The open score and what it drives: the source notation (the reference for "unchanged"), the
// edited score, the undo history and the synthesizer that turns edits into motion at once
// (architecture.md practice 5: a QObject wraps the passive core types and announces changes).

#include "notation/editjournal.h"
#include "notation/scoreedit.h"
#include "synthesis/conversiontemplate.h"
#include "synthesis/synthesissetup.h"
#include "widgets/backgroundwork.h"
#include "widgets/changeevent.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>

namespace kg::widgets {

class MotionDocument;

class ScoreDocument : public QObject {
    Q_OBJECT
public:
    using Progress = widgets::Progress; // share done; false cancels

    explicit ScoreDocument(MotionDocument& motion, QObject* parent = nullptr);
    ~ScoreDocument() override;

    // Notates the open clip afresh; the edits and the undo history are dropped.
    core::Status notate(const core::JointMapping& mapping, const core::NotationSettings& settings,
                        const Progress& progress = {});
    // Takes a score made from the open clip (e.g. read from a file) as the edited score; the
    // source is re-notated with its mapping and settings as the reference.
    core::Status adopt(core::Score edited, const QString& path, const Progress& progress = {});
    // What notate() and adopt() do in two halves, for long captures: the scores and the
    // synthesizer set up without changing anything (safe on another thread while this one only
    // reads the document), then installed as the open score. Cancelling fails with "cancelled".
    struct PreparedScore {
        std::unique_ptr<core::Score> source; // where the synthesizer reads it
        core::Score edited;
        std::unique_ptr<core::Synthesizer> synth;
        QString path;              // where the score was read from; empty for a fresh notation
        std::string journalHeader; // the edit journal's first line, when there is a journal
    };
    core::Result<PreparedScore> prepareNotation(const core::JointMapping& mapping,
                                                const core::NotationSettings& settings,
                                                const Progress& progress = {}) const;
    core::Result<PreparedScore> prepareAdoption(core::Score edited, const QString& path,
                                                const Progress& progress = {}) const;
    void install(PreparedScore prepared);
    // A new tempo map (docs/music.md, "Editing the tempo map") as one undo step named `text`:
    // the source motion notated again on `settings`, and where the score has edits the edited
    // motion too (its symbols equal to the new source's are the source's), so that the edits
    // stay as motion. Undo gives the score, its source and its motion back exactly; the title
    // and the music stay as they are. prepareRetiming is the long half (as prepareNotation).
    core::Result<PreparedScore> prepareRetiming(const core::NotationSettings& settings,
                                                const Progress& progress = {}) const;
    void retime(PreparedScore prepared, const QString& text);
    core::Status retime(const core::NotationSettings& settings, const QString& text);
    // For RetimeCommand: the open score, its source and synthesizer change places with `other`'s.
    void swapScore(PreparedScore& other);
    // The template synthesis follows; the motion is synthesized again.
    core::Status setConversion(const core::ConversionTemplate& conversion, const QString& name);
    // Forgets the score (a new clip without a score yet).
    void clear();
    // Keeps a journal of the edits from the next score on (`path` empty: none): every undo
    // step, undo and redo, so they can be recovered after a crash. The journal starts afresh
    // with each new score (notated or adopted) and is deleted when it is closed cleanly. It
    // lives beside the score once the score has a file in a folder that can be written
    // (".NAME.lnd.journal"), else at `path`; then `path` + "-at" names where it is, so that the
    // next start finds it from the application's journal folder.
    void setJournalPath(const QString& path) { m_journalPath = path; }
    QString journalPath() const { return QString::fromStdString(m_journal.path()); }
    // Why the journal could not be written (the first time it failed); empty while it works.
    QString journalProblem() const { return m_journalProblem; }

    bool hasScore() const { return m_synth != nullptr; }
    const core::Score& score() const { return m_score; }
    const core::Score& sourceScore() const { return m_source ? *m_source : m_score; }
    QUndoStack& undoStack() { return m_undo; }
    // Where the score was read from or saved to last; empty when never saved.
    QString path() const { return m_path; }
    bool isModified() const { return !m_undo.isClean() || m_headChanged; }
    // The score's printed title (docs/printing.md). Not an undo step (like the notation
    // settings): it marks the score modified until saved, and the journal keeps it.
    void setTitle(const QString& title);
    // The score's music (docs/music.md), or none. Like the title, not an undo step: it marks
    // the score modified and the journal keeps it; musicChanged() says so.
    void setMusic(const std::optional<core::MusicTrack>& music);
    // The music's offset alone (a drag of the waveform): as setMusic.
    void setMusicOffset(double offset);
    core::Status save(const QString& path);

    // Applies `edits` as one undo step named `text`. Returns false, changing nothing, when one
    // of them is refused; lastRefusal() says why.
    bool edit(std::vector<core::Edit> edits, const QString& text);
    QString lastRefusal() const { return m_refusal; }

    // A gesture (a drag) is one undo step however many times it moves: beginGesture() marks
    // the state it starts from, and each gestureEdit() replaces the gesture's edits with new
    // ones computed from that state (no edits: back to the start). A refused step keeps the
    // last one.
    int beginGesture();
    bool gestureEdit(int gesture, std::vector<core::Edit> edits, const QString& text);

    // For EditCommand: applies the edits in order and returns their inverses, or puts the score
    // back as it was and returns the refusal.
    core::Result<std::vector<core::Edit>> apply(const std::vector<core::Edit>& edits);
    void restoreNextId(std::uint64_t nextId) { m_score.nextId = nextId; }

    // True when `symbol` of `column` differs from the source's (inserted, moved, resized or
    // given another value).
    bool isEdited(const core::ColumnKey& column, const core::Symbol& symbol) const;
    // The synthesized motion: channel frames in the source's layout, and as a clip.
    const std::vector<double>& frames() const;
    core::Clip editedClip() const;

    // World positions of every node at `frame` of the motion as edited (the source's where there
    // is no score), as MotionDocument::sourcePositionsAt.
    const std::vector<glm::dvec3>& positionsAt(int frame);

signals:
    // The modified state changed by something that is not an undo step (the title).
    void modifiedChanged();
    // The music was set, taken away or shifted.
    void musicChanged();
    // A new score (What::Score), an edit, undo or redo of a column's ticks (What::Edit, one per
    // column), and after either the synthesized motion (What::Motion).
    void changed(const kg::widgets::ChangeEvent& event);

private:
    // The journal's header line is made only for a score that restarts the journal (a retime
    // goes on writing the running one: making it there costs a pass over every symbol).
    enum class Journal { Restart, Continue };
    core::Result<PreparedScore> prepare(core::Score source, core::Score edited, const QString& path,
                                        const Progress& progress,
                                        Journal journal = Journal::Restart) const;
    void restartJournal(const std::string& headerLine);
    QString journalFileFor() const; // where the journal of the score at m_path belongs
    void placeJournal();            // moves it there, and notes where it is
    void removeJournal();
    void noteJournal(const core::Status& written);
    void takeBack(const std::vector<core::Edit>& inverses); // undoes trial edits, last first
    void resynthesize(const core::EditSpan& span);
    void indexSource(); // m_sourceSymbols of m_source
    // Updates the synthesis over the spans (merged per column, the support columns first) and
    // gives the merged spans; announce() tells the views of them.
    std::vector<core::EditSpan> synthesizeSpans(const std::vector<core::EditSpan>& spans);
    void announce(const std::vector<core::EditSpan>& spans);
    bool replaceGestureStep(std::vector<core::Edit> edits, const QString& text);

    MotionDocument& m_motion;
    std::unique_ptr<core::Score> m_source; // with m_synth, which reads it
    // The source's symbols by column and id: the staff asks isEdited() of every symbol of a
    // column it redraws, and a column of an hour holds thousands.
    std::map<core::ColumnKey, std::unordered_map<std::uint64_t, const core::Symbol*>>
        m_sourceSymbols;
    core::Score m_score;
    core::ConversionTemplate m_conversion = core::ConversionTemplate::standard();
    std::unique_ptr<core::Synthesizer> m_synth;
    QUndoStack m_undo;
    QString m_path;
    bool m_headChanged = false; // the title or the music, since the last save or new score
    QString m_refusal;
    int m_gesture = 0;
    int m_gestureBase = 0;                                // the undo index the gesture started from
    std::optional<std::vector<core::EditSpan>> m_pending; // spans a gesture step changed
    QString m_journalPath;
    QString m_journalProblem;
    core::EditJournal m_journal;
    bool m_pushing = false; // a push moves the undo index too: journalled as "do", not "index"
};

} // namespace kg::widgets
