#include "widgets/scoredocument.h"

#include "notation/lndfile.h"
#include "notation/supportedits.h"
#include "util/atomicfile.h"
#include "widgets/editcommand.h"
#include "widgets/motiondocument.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <cmath>

#include <map>

namespace kg::widgets {

ScoreDocument::ScoreDocument(MotionDocument& motion, QObject* parent)
    : QObject(parent), m_motion(motion) {
    // A new clip makes the score (and the synthesizer reading the old clip) meaningless.
    connect(&motion, &MotionDocument::changed, this, [this](const ChangeEvent& event) {
        if (event.what == ChangeEvent::What::Clip)
            clear();
    });
    connect(&m_undo, &QUndoStack::indexChanged, this, [this](int index) {
        if (!m_pushing)
            noteJournal(m_journal.appendIndex(index));
    });
}

ScoreDocument::~ScoreDocument() {
    removeJournal(); // a clean end: nothing to recover
}

void ScoreDocument::restartJournal(const std::string& headerLine) {
    if (m_journalPath.isEmpty() || !m_synth)
        return;
    removeJournal();
    noteJournal(m_journal.open(journalFileFor().toStdString(), headerLine));
    placeJournal();
}

QString ScoreDocument::journalFileFor() const {
    if (!m_path.isEmpty()) {
        const QFileInfo score(m_path);
        const QFileInfo folder(score.absolutePath());
        if (folder.isDir() && folder.isWritable())
            return score.absolutePath() + QStringLiteral("/.") + score.fileName() +
                   QStringLiteral(".journal");
    }
    return m_journalPath;
}

void ScoreDocument::placeJournal() {
    if (m_journal.path().empty())
        return;
    // Where the journal is stays valid when it cannot be moved: only said on the console.
    if (core::Status moved = m_journal.moveTo(journalFileFor().toStdString()); !moved)
        qInfo("edit journal stays at %s: %s", m_journal.path().c_str(),
              moved.error().message.c_str());
    const QString link = m_journalPath + QStringLiteral("-at");
    const QString at = QString::fromStdString(m_journal.path());
    if (at == m_journalPath)
        QFile::remove(link);
    else
        noteJournal(core::writeFileAtomically(link.toStdString(), at.toStdString()));
}

void ScoreDocument::noteJournal(const core::Status& written) {
    // A journal that cannot be written only costs the recovery: editing goes on, and the
    // first problem is kept (journalProblem()) and said once on the console.
    if (written || !m_journalProblem.isEmpty())
        return;
    m_journalProblem = QString::fromStdString(written.error().format());
    qWarning("edit journal: %s", qPrintable(m_journalProblem));
}

void ScoreDocument::takeBack(const std::vector<core::Edit>& inverses) {
    // The inverse of an edit just made cannot be refused; if it ever were, say so.
    for (auto it = inverses.rbegin(); it != inverses.rend(); ++it)
        if (core::Result<core::Edit> undone = core::applyEdit(m_score, *it); !undone)
            qCritical("taking an edit back failed: %s", undone.error().message.c_str());
}

void ScoreDocument::resynthesize(const core::EditSpan& span) {
    core::Status updated = m_synth->update(m_score, span.column, span.begin, span.end);
    if (!updated) // never expected: the whole motion again is always possible
        updated = m_synth->synthesize(m_score);
    if (!updated)
        qCritical("synthesis failed: %s", updated.error().message.c_str());
}

void ScoreDocument::removeJournal() {
    m_journal.remove();
    if (!m_journalPath.isEmpty())
        QFile::remove(m_journalPath + QStringLiteral("-at"));
}

core::Status ScoreDocument::notate(const core::JointMapping& mapping,
                                   const core::NotationSettings& settings,
                                   const Progress& progress) {
    core::Result<PreparedScore> prepared = prepareNotation(mapping, settings, progress);
    if (!prepared)
        return prepared.error();
    install(std::move(prepared).value());
    return core::Done{};
}

core::Status ScoreDocument::adopt(core::Score edited, const QString& path,
                                  const Progress& progress) {
    core::Result<PreparedScore> prepared = prepareAdoption(std::move(edited), path, progress);
    if (!prepared)
        return prepared.error();
    install(std::move(prepared).value());
    return core::Done{};
}

namespace {
// Notation takes most of setting a score up; the synthesizer's first pass the rest.
constexpr double kNotationShare = 0.8;

ScoreDocument::Progress notationPart(const ScoreDocument::Progress& progress) {
    if (!progress)
        return {};
    return [progress](double share) { return progress(share * kNotationShare); };
}
} // namespace

core::Result<ScoreDocument::PreparedScore>
ScoreDocument::prepareNotation(const core::JointMapping& mapping,
                               const core::NotationSettings& settings,
                               const Progress& progress) const {
    const core::NotatorJob job{
        .clip = &m_motion.clip(),
        .skeleton = &m_motion.skeleton(),
        .mapping = &mapping,
        .settings = settings,
        .source = {.path = m_motion.path().toStdString(), .hash = m_motion.contentHash()},
        .progress = notationPart(progress)};
    core::Result<core::Score> source = job.run();
    if (!source)
        return source.error();
    core::Score edited = *source;
    return prepare(std::move(source).value(), std::move(edited), {}, progress);
}

core::Result<ScoreDocument::PreparedScore>
ScoreDocument::prepareAdoption(core::Score edited, const QString& path,
                               const Progress& progress) const {
    core::Result<core::Score> source =
        core::notateReference(m_motion.clip(), m_motion.skeleton(), edited, notationPart(progress));
    if (!source)
        return source.error();
    return prepare(std::move(source).value(), std::move(edited), path, progress);
}

core::Result<ScoreDocument::PreparedScore>
ScoreDocument::prepare(core::Score source, core::Score edited, const QString& path,
                       const Progress& progress, Journal journal) const {
    // The source on the heap: the synthesizer keeps its address, which must survive install().
    PreparedScore prepared{.source = std::make_unique<core::Score>(std::move(source)),
                           .edited = std::move(edited),
                           .path = path};
    if (progress && !progress(kNotationShare))
        return core::cancelledError();
    auto synth = core::startSynthesizer({.source = &m_motion.clip(),
                                         .skeleton = &m_motion.skeleton(),
                                         .sourceNotation = prepared.source.get(),
                                         .conversion = &m_conversion},
                                        prepared.edited);
    if (!synth)
        return synth.error();
    prepared.synth = std::move(synth).value();
    if (!m_journalPath.isEmpty() && journal == Journal::Restart)
        prepared.journalHeader = core::EditJournal::headerLine(
            {path.toStdString(), static_cast<long>(QCoreApplication::applicationPid())},
            prepared.edited);
    if (progress)
        (void)progress(1.0); // all done: too late to cancel
    return prepared;
}

void ScoreDocument::install(PreparedScore prepared) {
    m_synth = std::move(prepared.synth);
    m_source = std::move(prepared.source);
    indexSource();
    m_score = std::move(prepared.edited);
    m_headChanged = false;
    m_pushing = true; // clearing is no undo
    m_undo.clear();
    m_pushing = false;
    m_path = prepared.path;
    emit changed({.what = ChangeEvent::What::Score});
    emit changed({.what = ChangeEvent::What::Motion});
    restartJournal(prepared.journalHeader);
}

core::Result<ScoreDocument::PreparedScore>
ScoreDocument::prepareRetiming(const core::NotationSettings& settings,
                               const Progress& progress) const {
    if (!m_synth)
        return core::Error{.code = core::ErrorCode::Invalid, .message = "there is no score"};
    const bool edited = m_score.columns != m_source->columns;
    // The notation share of the progress: the source's first, then the edited motion's.
    auto share = [&](double from, double to) -> Progress {
        if (!progress)
            return {};
        return [=](double done) { return progress((from + done * (to - from)) * kNotationShare); };
    };
    core::NotatorJob job{.clip = &m_motion.clip(),
                         .skeleton = &m_motion.skeleton(),
                         .mapping = &m_score.mapping,
                         .settings = settings,
                         .source = {.path = m_score.source.path, .hash = m_score.source.hash},
                         .progress = share(0.0, edited ? 0.5 : 1.0)};
    core::Result<core::Score> source = job.run();
    if (!source)
        return source.error();
    core::Score score = *source;
    if (edited) {
        const core::Clip motion = m_synth->clip();
        job.clip = &motion;
        job.progress = share(0.5, 1.0);
        core::Result<core::Score> notated = job.run();
        if (!notated)
            return notated.error();
        score = core::withSourceSymbols(std::move(notated).value(), *source);
        score.source = source->source;
    }
    score.title = m_score.title;
    score.music = m_score.music;
    score.conversionTemplate = m_score.conversionTemplate;
    return prepare(std::move(source).value(), std::move(score), m_path, progress,
                   Journal::Continue);
}

void ScoreDocument::retime(PreparedScore prepared, const QString& text) {
    const core::NotationSettings settings = prepared.edited.settings;
    m_pushing = true;
    m_undo.push(new RetimeCommand(*this, std::move(prepared), text)); // redo() swaps it in
    m_pushing = false;
    noteJournal(m_journal.appendRetime(settings));
}

core::Status ScoreDocument::retime(const core::NotationSettings& settings, const QString& text) {
    core::Result<PreparedScore> prepared = prepareRetiming(settings);
    if (!prepared)
        return prepared.error();
    retime(std::move(prepared).value(), text);
    return core::Done{};
}

void ScoreDocument::swapScore(PreparedScore& other) {
    // The title, the music and the conversion are not undo steps: they stay as they are now.
    const bool resynthesize = other.edited.conversionTemplate != m_score.conversionTemplate;
    other.edited.title = m_score.title;
    other.edited.music = m_score.music;
    other.edited.conversionTemplate = m_score.conversionTemplate;
    std::swap(m_source, other.source);
    std::swap(m_score, other.edited);
    std::swap(m_synth, other.synth);
    indexSource();
    if (resynthesize)
        if (core::Status done = m_synth->synthesize(m_score); !done)
            qCritical("synthesis failed: %s", done.error().message.c_str());
    emit changed({.what = ChangeEvent::What::Score});
    emit changed({.what = ChangeEvent::What::Motion});
}

void ScoreDocument::clear() {
    m_synth.reset();
    m_pushing = true;
    m_undo.clear();
    m_pushing = false;
    removeJournal();
    m_source.reset();
    indexSource();
    m_score = {};
    m_path.clear();
    emit changed({.what = ChangeEvent::What::Score});
}

core::Status ScoreDocument::setConversion(const core::ConversionTemplate& conversion,
                                          const QString& name) {
    m_conversion = conversion;
    m_score.conversionTemplate = name.toStdString();
    if (!m_synth)
        return core::Done{};
    if (core::Status s = m_synth->synthesize(m_score); !s)
        return s;
    emit changed({.what = ChangeEvent::What::Motion});
    return core::Done{};
}

void ScoreDocument::setTitle(const QString& title) {
    const std::string text = title.toStdString();
    if (!m_synth || text == m_score.title)
        return;
    m_score.title = text;
    m_headChanged = true;
    noteJournal(m_journal.appendTitle(text));
    emit modifiedChanged();
}

void ScoreDocument::setMusic(const std::optional<core::MusicTrack>& music) {
    if (!m_synth || music == m_score.music)
        return;
    m_score.music = music;
    m_headChanged = true;
    noteJournal(m_journal.appendMusic(music));
    emit musicChanged();
    emit modifiedChanged();
}

void ScoreDocument::setMusicOffset(double offset) {
    if (!m_score.music || !std::isfinite(offset))
        return;
    core::MusicTrack music = *m_score.music;
    music.offset = offset;
    setMusic(music);
}

core::Status ScoreDocument::save(const QString& path) {
    if (core::Status s = core::saveScoreFile(m_score, path.toStdString()); !s)
        return s;
    m_path = path;
    m_headChanged = false;
    m_undo.setClean();
    emit modifiedChanged();
    placeJournal(); // beside the score now that it has a file
    return core::Done{};
}

bool ScoreDocument::edit(std::vector<core::Edit> edits, const QString& text) {
    if (!m_synth || edits.empty())
        return false;
    // Try them first (and take them back): QUndoCommand::redo cannot refuse.
    // Each edit with what keeps the weight consistent (a gesture freeing a supporting leg cuts
    // its supports first); the command holds them all, so that undo and the journal see them.
    const std::uint64_t nextId = m_score.nextId;
    std::vector<core::Edit> inverses, expanded;
    bool refused = false;
    for (const core::Edit& e : edits) {
        core::Result<std::vector<core::Edit>> steps = core::editsKeepingWeight(m_score, e);
        if (!steps) {
            m_refusal = QString::fromStdString(steps.error().message);
            refused = true;
            break;
        }
        for (const core::Edit& step : *steps) {
            core::Result<core::Edit> inverse = core::applyEdit(m_score, step);
            if (!inverse) {
                m_refusal = QString::fromStdString(inverse.error().message);
                refused = true;
                break;
            }
            inverses.push_back(std::move(inverse).value());
            expanded.push_back(step);
        }
        if (refused)
            break;
    }
    takeBack(inverses);
    m_score.nextId = nextId;
    if (refused)
        return false;
    auto* command = new EditCommand(*this, std::move(expanded), text);
    m_pushing = true;
    m_undo.push(command); // runs redo(), which gives inserted symbols their ids
    m_pushing = false;
    noteJournal(m_journal.appendDo(command->edits()));
    return true;
}

int ScoreDocument::beginGesture() {
    m_gestureBase = m_undo.index();
    return ++m_gesture;
}

bool ScoreDocument::gestureEdit(int gesture, std::vector<core::Edit> edits, const QString& text) {
    if (gesture != m_gesture)
        return false;
    // A step undoes the last one and applies the new: synthesized once over both (undoing it
    // alone would solve the frames back only to solve them again) and announced once, per column.
    m_pending.emplace();
    const bool done = replaceGestureStep(std::move(edits), text);
    const std::vector<core::EditSpan> spans = std::move(*m_pending);
    m_pending.reset();
    announce(synthesizeSpans(spans));
    return done;
}

bool ScoreDocument::replaceGestureStep(std::vector<core::Edit> edits, const QString& text) {
    const bool stepped = m_undo.index() > m_gestureBase;
    if (edits.empty()) {
        if (stepped) // the last step stays behind as a redo
            m_undo.undo();
        return true;
    }
    if (stepped)
        m_undo.undo(); // back to the gesture's start; the push below drops the old step
    if (edit(std::move(edits), text))
        return true;
    if (stepped)
        m_undo.redo();
    return false;
}

core::Result<std::vector<core::Edit>> ScoreDocument::apply(const std::vector<core::Edit>& edits) {
    std::vector<core::Edit> inverses;
    std::vector<core::EditSpan> spans;
    for (const core::Edit& e : edits) {
        const core::EditSpan span = core::editSpan(m_score, e);
        core::Result<core::Edit> inverse = core::applyEdit(m_score, e);
        if (!inverse) {
            takeBack(inverses);
            return inverse.error();
        }
        inverses.push_back(std::move(inverse).value());
        spans.push_back(span);
    }
    if (m_pending) { // inside a gesture step: synthesized and announced once at its end
        m_pending->insert(m_pending->end(), spans.begin(), spans.end());
        return inverses;
    }
    announce(synthesizeSpans(spans));
    return inverses;
}

std::vector<core::EditSpan>
ScoreDocument::synthesizeSpans(const std::vector<core::EditSpan>& spans) {
    // One synthesizer update per column over the union of its spans: a drag step is several
    // edits of one column (and the undo of the step before it), and each update re-plans the
    // whole column.
    std::map<core::ColumnKey, core::EditSpan> byColumn;
    for (const core::EditSpan& span : spans) {
        auto [it, fresh] = byColumn.try_emplace(span.column, span);
        it->second.begin = std::min(it->second.begin, span.begin);
        it->second.end = std::max(it->second.end, span.end);
    }
    // The support columns first: they re-plan the weight and the legs' columns, so that the
    // updates of the legs' own columns after them solve with every plan final.
    std::vector<core::EditSpan> done;
    for (bool supports : {true, false})
        for (const auto& [column, span] : byColumn)
            if ((column.part == core::BodyPart::Support) == supports) {
                resynthesize(span);
                done.push_back(span);
            }
    return done;
}

void ScoreDocument::announce(const std::vector<core::EditSpan>& spans) {
    for (const core::EditSpan& span : spans)
        emit changed({.what = ChangeEvent::What::Edit,
                      .column = span.column,
                      .begin = span.begin,
                      .end = span.end});
    if (!spans.empty())
        emit changed({.what = ChangeEvent::What::Motion});
}

void ScoreDocument::indexSource() {
    m_sourceSymbols.clear();
    if (!m_source)
        return;
    for (const core::ScoreColumn& column : m_source->columns) {
        auto& byId = m_sourceSymbols[column.key];
        byId.reserve(column.symbols.size());
        for (const core::Symbol& s : column.symbols)
            byId.emplace(s.id, &s);
    }
}

bool ScoreDocument::isEdited(const core::ColumnKey& column, const core::Symbol& symbol) const {
    const core::Symbol* original = nullptr;
    if (auto source = m_sourceSymbols.find(column); source != m_sourceSymbols.end())
        if (auto found = source->second.find(symbol.id); found != source->second.end())
            original = found->second;
    return !original || original->start != symbol.start || original->duration != symbol.duration ||
           !(original->value == symbol.value);
}

const std::vector<double>& ScoreDocument::frames() const {
    static const std::vector<double> none;
    return m_synth ? m_synth->frames() : none;
}

const std::vector<glm::dvec3>& ScoreDocument::positionsAt(int frame) {
    return m_synth ? m_motion.positionsOf(m_synth->frames(), frame)
                   : m_motion.sourcePositionsAt(frame);
}

core::Clip ScoreDocument::editedClip() const {
    return m_synth ? m_synth->clip() : m_motion.clip();
}

} // namespace kg::widgets
