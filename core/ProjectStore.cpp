#include "ProjectStore.h"

#include "BrushPresetJson.h"

#include "Project.h"

#include <input/SessionReader.h>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSysInfo>
#include <QUndoStack>
#include <QUuid>
#include <QtConcurrent/QtConcurrentMap>

#include <sqlite3.h>
#include <zstd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ug::core {

namespace {

QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::ProjectStore", s);
}

// Thrown inside this file only; turned into Result.error at the API boundary.
struct StoreError
{
    QString message;
};
struct Cancelled
{
};

// Temporary files of saves of `dest` (dest.saving-HOST-PID-ID, and their journals) that a
// process of this machine which no longer runs left behind (it was killed mid-save).
void removeAbandonedSaves(const QString& dest, const QString& host)
{
    const QFileInfo target(dest);
    const QDir folder = target.absoluteDir();
    // Matched by hand, case and all (a name filter ignores case and reads ? and [ as wildcards:
    // P.ugproj would have matched p.ugproj's temporaries).
    const QString prefix = target.fileName() + QStringLiteral(".saving-") + host + QLatin1Char('-');
    const QRegularExpression tail(QStringLiteral("^(\\d+)-[0-9a-f]{12}$"));
    // A file some process holds a lock on (SQLite locks its database while it writes) is in use,
    // whatever its name says: another machine of the same name on a shared folder, a container.
    auto locked = [](const QString& file) {
        const int fd = ::open(QFile::encodeName(file).constData(), O_RDONLY | O_CLOEXEC);
        if (fd < 0)
            return errno != ENOENT;
        struct flock l = {};
        l.l_type = F_WRLCK;
        l.l_whence = SEEK_SET;
        const bool held = ::fcntl(fd, F_GETLK, &l) != 0 || l.l_type != F_UNLCK;
        ::close(fd);
        return held;
    };
    for (const QString& name : folder.entryList(QDir::Files | QDir::Hidden | QDir::System)) {
        if (!name.startsWith(prefix, Qt::CaseSensitive))
            continue;
        const QRegularExpressionMatch m = tail.match(name.mid(prefix.size()));
        if (!m.hasMatch())
            continue; // a journal goes with its database below
        bool ok = false;
        const qint64 pid = m.captured(1).toLongLong(&ok);
        if (!ok || pid <= 0 || pid == QCoreApplication::applicationPid())
            continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH)
            continue; // still running (or not ours to ask): its save may be under way
        const QString file = folder.filePath(name);
        if (locked(file))
            continue;
        QFile::remove(file + QStringLiteral("-journal"));
        QFile::remove(file);
    }
}

[[noreturn]] void fail(const QString& message)
{
    throw StoreError{message};
}

constexpr int kKeyBytes = 16;
using Key = std::array<std::uint8_t, kKeyBytes>;
struct KeyHash
{
    std::size_t operator()(const Key& k) const
    {
        std::size_t h;
        std::memcpy(&h, k.data(), sizeof h);
        return h;
    }
};
using KeySet = std::unordered_set<Key, KeyHash>;
const Key kEmptyKey{};

QString hex(const Key& k)
{
    return QString::fromLatin1(QByteArray(reinterpret_cast<const char*>(k.data()), kKeyBytes).toHex().left(12));
}

Key keyOf(const sim::Plane& plane)
{
    sim::Plane::Key full;
    if (!plane.cachedKey(full)) {
        QCryptographicHash h(QCryptographicHash::Blake2b_256);
        h.addData(QByteArrayView(reinterpret_cast<const char*>(plane.data()), sim::kPlaneBytes));
        const QByteArray r = h.result();
        std::memcpy(full.data(), r.constData(), full.size());
        plane.setCachedKey(full);
    }
    Key k;
    std::memcpy(k.data(), full.data(), kKeyBytes);
    if (k == kEmptyKey)
        k[0] = 1; // the all-zero key means "empty plane" in grid lists
    return k;
}

// Codec 1: the four bytes of each float32 (little endian) split into four streams, then
// zstd. Floats of smooth paint share exponent bytes, which compress far better apart.
constexpr int kCodecShuffledZstd = 1;
constexpr std::size_t kMaxStoredPlane = ZSTD_COMPRESSBOUND(sim::kPlaneBytes);

QByteArray compressPlane(const sim::Plane& plane)
{
    std::array<std::uint8_t, sim::kPlaneBytes> shuffled;
    const auto* src = reinterpret_cast<const std::uint8_t*>(plane.data());
    for (int i = 0; i < sim::kTileCells; ++i)
        for (int b = 0; b < 4; ++b)
            shuffled[std::size_t(b * sim::kTileCells + i)] = src[i * 4 + b];
    QByteArray out(int(kMaxStoredPlane), Qt::Uninitialized);
    const std::size_t n = ZSTD_compress(out.data(), kMaxStoredPlane, shuffled.data(), shuffled.size(), 1);
    if (ZSTD_isError(n))
        fail(tr("cannot compress canvas data: %1").arg(QString::fromUtf8(ZSTD_getErrorName(n))));
    out.truncate(int(n));
    return out;
}

// --- SQLite wrappers -------------------------------------------------------------------

// What the store was doing when SQLite failed, for the message.
enum class Activity { Open, Save };

// SQLite's own messages are English and name neither the file nor what was under way: the
// user gets a sentence that names both and says what is wrong in words to act on (the common
// codes each have theirs), with SQLite's text kept after it as the detail.
QString sqliteFailure(const QString& path, Activity activity, int rc, const QString& detail)
{
    QString what;
    switch (rc & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        what = tr(
            "another program is using the file and holds it locked; close the project there and try again");
        break;
    case SQLITE_READONLY:
        what = tr("the file, or its folder, may not be written to");
        break;
    case SQLITE_FULL:
        what = tr("the disk is full");
        break;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
        what = tr("the file is damaged: it is not a readable project database");
        break;
    case SQLITE_CANTOPEN:
        what = tr("the file cannot be opened: check that it and its folder exist and may be accessed");
        break;
    case SQLITE_IOERR:
        what = tr("reading or writing the disk failed (a failing disk, or a lost network share)");
        break;
    case SQLITE_PERM:
    case SQLITE_AUTH:
        what = tr("access to the file was denied");
        break;
    case SQLITE_NOMEM:
        what = tr("there is not enough memory");
        break;
    default:
        what = tr("the project database reported an error");
        break;
    }
    return activity == Activity::Save
               ? tr("%1: cannot save the project: %2 (SQLite: %3)").arg(path, what, detail)
               : tr("%1: cannot open the project: %2 (SQLite: %3)").arg(path, what, detail);
}

class Db
{
public:
    // `shownAs`: the path messages name (a save writes a temporary file first); empty: `file`.
    Db(const QString& file, int flags, Activity activity, const QString& shownAs = {})
        : m_path(shownAs.isEmpty() ? file : shownAs), m_activity(activity)
    {
        const int rc = sqlite3_open_v2(QFile::encodeName(file).constData(), &m_db, flags, nullptr);
        if (rc != SQLITE_OK) {
            const int code = m_db ? sqlite3_extended_errcode(m_db) : rc;
            const QString why = m_db ? QString::fromUtf8(sqlite3_errmsg(m_db)) : QString::fromUtf8(sqlite3_errstr(rc));
            sqlite3_close(m_db);
            m_db = nullptr;
            fail(sqliteFailure(m_path, m_activity, code, why));
        }
        sqlite3_extended_result_codes(m_db, 1);
        sqlite3_busy_timeout(m_db, 5000);
    }
    Db(sqlite3* db, const QString& path, Activity activity) : m_db(db), m_path(path), m_activity(activity) {}
    ~Db() { sqlite3_close(m_db); }
    Db(const Db&) = delete;
    Db& operator=(const Db&) = delete;
    sqlite3* handle() const { return m_db; }
    const QString& path() const { return m_path; }

    void exec(const char* sql)
    {
        char* err = nullptr;
        if (const int rc = sqlite3_exec(m_db, sql, nullptr, nullptr, &err); rc != SQLITE_OK) {
            const QString why = QString::fromUtf8(err ? err : sqlite3_errmsg(m_db));
            sqlite3_free(err);
            fail(sqliteFailure(m_path, m_activity, rc, why));
        }
    }
    [[noreturn]] void raise() const
    {
        fail(sqliteFailure(m_path, m_activity, sqlite3_extended_errcode(m_db),
                           QString::fromUtf8(sqlite3_errmsg(m_db))));
    }
    std::int64_t pragmaInt(const char* sql);

private:
    sqlite3* m_db = nullptr;
    QString m_path;
    Activity m_activity;
};

class Stmt
{
public:
    Stmt(Db& db, const char* sql) : m_db(db)
    {
        if (sqlite3_prepare_v2(db.handle(), sql, -1, &m_stmt, nullptr) != SQLITE_OK)
            db.raise();
    }
    ~Stmt() { sqlite3_finalize(m_stmt); }
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;

    Stmt& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(m_stmt, i, v)); }
    Stmt& bind(int i, double v) { return check(sqlite3_bind_double(m_stmt, i, v)); }
    Stmt& bind(int i, const QString& v)
    {
        const QByteArray u = v.toUtf8();
        return check(sqlite3_bind_text(m_stmt, i, u.constData(), int(u.size()), SQLITE_TRANSIENT));
    }
    Stmt& bind(int i, const QByteArray& v)
    {
        return check(sqlite3_bind_blob(m_stmt, i, v.constData(), int(v.size()), SQLITE_TRANSIENT));
    }
    Stmt& bindStatic(int i, const void* data, int size)
    {
        return check(sqlite3_bind_blob(m_stmt, i, data, size, SQLITE_STATIC));
    }
    // true while there is a row
    bool step()
    {
        const int rc = sqlite3_step(m_stmt);
        if (rc == SQLITE_ROW)
            return true;
        if (rc == SQLITE_DONE)
            return false;
        m_db.raise();
    }
    void run()
    {
        while (step()) {
        }
        sqlite3_reset(m_stmt);
        sqlite3_clear_bindings(m_stmt);
    }
    int type(int c) const { return sqlite3_column_type(m_stmt, c); }
    QString columnName(int c) const { return QString::fromUtf8(sqlite3_column_name(m_stmt, c)); }
    std::int64_t integer(int c) const { return sqlite3_column_int64(m_stmt, c); }
    double real(int c) const { return sqlite3_column_double(m_stmt, c); }
    QString text(int c) const
    {
        const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(m_stmt, c));
        return QString::fromUtf8(p, sqlite3_column_bytes(m_stmt, c));
    }
    QByteArray blob(int c) const
    {
        const auto* p = static_cast<const char*>(sqlite3_column_blob(m_stmt, c));
        return QByteArray(p, sqlite3_column_bytes(m_stmt, c));
    }
    const void* blobData(int c) const { return sqlite3_column_blob(m_stmt, c); }
    int bytes(int c) const { return sqlite3_column_bytes(m_stmt, c); }

private:
    Stmt& check(int rc)
    {
        if (rc != SQLITE_OK)
            m_db.raise();
        return *this;
    }
    Db& m_db;
    sqlite3_stmt* m_stmt = nullptr;
};

std::int64_t Db::pragmaInt(const char* sql)
{
    Stmt s(*this, sql);
    return s.step() ? s.integer(0) : 0;
}

// --- schema ----------------------------------------------------------------------------

const char* const kSchemaCurrent = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value) WITHOUT ROWID;
CREATE TABLE palette(idx INTEGER PRIMARY KEY, name TEXT NOT NULL, k_r REAL, k_g REAL, k_b REAL,
    s_r REAL, s_g REAL, s_b REAL, density REAL, staining REAL, granulation REAL);
CREATE TABLE scenes(id INTEGER PRIMARY KEY, ord INTEGER NOT NULL, name TEXT NOT NULL);
CREATE TABLE shots(id INTEGER PRIMARY KEY, scene_id INTEGER NOT NULL, ord INTEGER NOT NULL, name TEXT NOT NULL,
    ref_data BLOB, ref_name TEXT, ref_opacity REAL, ref_above INTEGER, guides TEXT);
CREATE TABLE layers(id INTEGER PRIMARY KEY, shot_id INTEGER NOT NULL, ord INTEGER NOT NULL, name TEXT NOT NULL,
    medium TEXT NOT NULL, visible INTEGER, locked INTEGER, opacity REAL, drying_speed REAL,
    permanently_wet INTEGER, slots TEXT, mask_grid INTEGER, mask_enabled INTEGER, mask_inverted INTEGER);
CREATE TABLE frames(id INTEGER PRIMARY KEY, shot_id INTEGER NOT NULL, ord INTEGER NOT NULL, hold INTEGER,
    is_key INTEGER, key_label TEXT, input BLOB);
CREATE TABLE canvases(frame_id INTEGER NOT NULL, layer_id INTEGER NOT NULL, grid_id INTEGER NOT NULL,
    PRIMARY KEY(frame_id, layer_id)) WITHOUT ROWID;
CREATE TABLE grids(id INTEGER PRIMARY KEY, width INTEGER NOT NULL, height INTEGER NOT NULL,
    channels TEXT NOT NULL, planes BLOB NOT NULL);
CREATE TABLE planes(hash BLOB PRIMARY KEY, codec INTEGER NOT NULL, data BLOB NOT NULL) WITHOUT ROWID;
)sql";

// Schema 1 (Underglass 0.0.x) had no recorded input per frame and no reference image.
void migrateFrom1(Db& db)
{
    db.exec("ALTER TABLE frames ADD COLUMN input BLOB;"
            "ALTER TABLE shots ADD COLUMN ref_data BLOB;"
            "ALTER TABLE shots ADD COLUMN ref_name TEXT;"
            "ALTER TABLE shots ADD COLUMN ref_opacity REAL;"
            "ALTER TABLE shots ADD COLUMN ref_above INTEGER;"
            "PRAGMA user_version = 2;");
}

// Schema 2 had no keyframed guides.
void migrateFrom2(Db& db)
{
    db.exec("ALTER TABLE shots ADD COLUMN guides TEXT; PRAGMA user_version = 3;");
}

void migrate(Db& db, std::int64_t from)
{
    if (from <= 1)
        migrateFrom1(db);
    if (from <= 2)
        migrateFrom2(db);
}

// --- preflight -------------------------------------------------------------------------

void preflight(const QString& path)
{
    QFileInfo info(path);
    if (!info.exists())
        fail(tr("%1: no such file").arg(path));
    if (!info.isFile())
        fail(tr("%1: not a file").arg(path));
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        fail(tr("%1: cannot read: %2").arg(path, f.errorString()));
    const QByteArray header = f.read(100);
    static const QByteArray magic("SQLite format 3\0", 16);
    if (header.size() < 16 || !header.startsWith(magic))
        fail(tr("%1: not an Underglass project (not an SQLite database)").arg(path));
    if (header.size() < 100)
        fail(tr("%1: the file is truncated (%2 bytes)").arg(path).arg(info.size()));
    auto be32 = [&](int at) {
        return (std::uint32_t(std::uint8_t(header[at])) << 24) | (std::uint32_t(std::uint8_t(header[at + 1])) << 16) |
               (std::uint32_t(std::uint8_t(header[at + 2])) << 8) | std::uint32_t(std::uint8_t(header[at + 3]));
    };
    std::uint32_t pageSize = (std::uint32_t(std::uint8_t(header[16])) << 8) | std::uint8_t(header[17]);
    if (pageSize == 1)
        pageSize = 65536;
    const std::uint32_t pages = be32(28);
    // The in-header size is valid when the change counter matches "version-valid-for".
    if (pages > 0 && be32(24) == be32(92)) {
        const qint64 expected = qint64(pages) * pageSize;
        if (info.size() < expected && !QFileInfo::exists(path + QStringLiteral("-journal")))
            fail(tr("%1: the file is truncated (%2 of %3 bytes)").arg(path).arg(info.size()).arg(expected));
    }
    if (be32(68) != ProjectStore::kApplicationId)
        fail(tr("%1: not an Underglass project (application id 0x%2)")
                 .arg(path, QString::number(be32(68), 16).rightJustified(8, QLatin1Char('0'))));
}

// --- loading ---------------------------------------------------------------------------

struct GridRow
{
    int width = 0, height = 0;
    QStringList channels;
    std::size_t tiles = 0;
    // The zstd plane list (tiles * channels keys), its declared size checked: unpacked only
    // while it is read (the file holds it, so it takes no more memory than the file's size).
    QByteArray packed;
};

// The longest texts a project holds, the same on saving and loading (a save refuses a longer
// one; a load refuses one instead of cutting it short): names, labels and the slot list, and
// the settings' texts (the brush presets' JSON grows with every preset).
constexpr int kMaxNameChars = 65536;
constexpr int kMaxSettingChars = 64 << 20;
// And the largest data: a shot's reference image and guides, a frame's recorded input.
constexpr qsizetype kMaxReferenceBytes = qsizetype(512) << 20;
constexpr qsizetype kMaxGuidesBytes = qsizetype(64) << 20;
constexpr qsizetype kMaxInputBytes = qsizetype(256) << 20;

class Loader
{
public:
    // `schema`: the version the file was written with (before any migration of its copy).
    Loader(Db& db, std::int64_t schema, const ProjectStore::Progress& progress)
        : m_db(db), m_schema(schema), m_progress(progress)
    {
    }
    DocumentSnapshot run();

private:
    [[noreturn]] void bad(const QString& what) { fail(tr("%1: %2").arg(m_db.path(), what)); }
    void readMeta();
    void readPalette();
    // Only the grids something refers to (id -> used as a mask), each with at most the
    // channels its use has.
    void readGrids(const std::unordered_map<std::int64_t, bool>& uses);
    std::vector<Key> unpack(std::int64_t id, const GridRow& g);
    // Where a plane is used, for an error about it: "shot 'S', frame 2, layer 'L', tile (x, y),
    // channel 'c'" of the first canvas or mask holding it.
    using PlaceOf = std::function<QString(const Key&)>;
    void readPlanes(const PlaceOf& placeOf);
    // The tile and channel of the grid where `key` is; empty when the grid does not hold it.
    QString tileOf(std::int64_t gridId, const Key& key);
    sim::TiledGrid buildGrid(std::int64_t gridId, int channelCount, bool canvas, const QString& owner);
    QVariant metaValue(const char* key);
    double metaReal(const char* key, double lo, double hi);
    std::int64_t metaInt(const char* key, std::int64_t lo, std::int64_t hi);
    QString metaText(const char* key);
    // Column c's text, refused (naming `what`) beyond kMaxNameChars.
    QString boundedText(const Stmt& s, int c, const QString& what);
    // Refuses a row whose columns do not hold their types: per column of the query, I an
    // integer, R a number, T text, B a blob; lower case also takes NULL, ? anything. Values of
    // another type would otherwise be read as 0, an empty text or a rounded number.
    void checkRow(const Stmt& s, const char* table, const char* types);
    // Column c as a boolean: 0 or 1 (NULL, where checkRow let one through, is false).
    bool flag(const Stmt& s, int c, const char* table);

    Db& m_db;
    std::int64_t m_schema;
    const ProjectStore::Progress& m_progress;
    DocumentSnapshot m_doc;
    std::map<QString, QVariant> m_meta;
    std::unordered_map<std::int64_t, GridRow> m_grids;
    std::unordered_map<Key, sim::PlanePtr, KeyHash> m_planes;
};

QVariant Loader::metaValue(const char* key)
{
    auto it = m_meta.find(QString::fromLatin1(key));
    if (it == m_meta.end())
        bad(tr("project setting '%1' is missing").arg(QString::fromLatin1(key)));
    return it->second;
}

void Loader::checkRow(const Stmt& s, const char* table, const char* types)
{
    for (int c = 0; types[c]; ++c) {
        const char want = types[c];
        const int t = s.type(c);
        if (want == '?' || (t == SQLITE_NULL && std::islower(static_cast<unsigned char>(want))))
            continue;
        bool ok = false;
        switch (std::toupper(static_cast<unsigned char>(want))) {
        case 'I':
            ok = t == SQLITE_INTEGER;
            break;
        case 'R':
            ok = t == SQLITE_INTEGER || t == SQLITE_FLOAT;
            break;
        case 'T':
            ok = t == SQLITE_TEXT;
            break;
        case 'B':
            ok = t == SQLITE_BLOB;
            break;
        default:
            break;
        }
        if (ok)
            continue;
        auto typeName = [](int type) {
            switch (type) {
            case SQLITE_INTEGER:
                return tr("an integer");
            case SQLITE_FLOAT:
                return tr("a fractional number");
            case SQLITE_TEXT:
                return tr("text");
            case SQLITE_BLOB:
                return tr("binary data");
            default:
                return tr("nothing (NULL)");
            }
        };
        QString expected;
        switch (std::toupper(static_cast<unsigned char>(want))) {
        case 'I':
            expected = tr("an integer");
            break;
        case 'R':
            expected = tr("a number");
            break;
        case 'T':
            expected = tr("text");
            break;
        default:
            expected = tr("binary data");
            break;
        }
        const QString row =
            s.type(0) == SQLITE_BLOB ? QString::fromLatin1(s.blob(0).toHex().left(12)) : s.text(0).left(40);
        bad(tr("table '%1', row %2: column '%3' holds %4, expected %5")
                .arg(QString::fromLatin1(table), row, s.columnName(c), typeName(t), expected));
    }
}

bool Loader::flag(const Stmt& s, int c, const char* table)
{
    if (s.type(c) == SQLITE_NULL)
        return false;
    const std::int64_t v = s.integer(c);
    if (v != 0 && v != 1)
        bad(tr("table '%1', row %2: column '%3' is %4, expected 0 or 1")
                .arg(QString::fromLatin1(table), s.text(0).left(40), s.columnName(c))
                .arg(v));
    return v == 1;
}

QString Loader::boundedText(const Stmt& s, int c, const QString& what)
{
    QString t = s.text(c);
    if (t.size() > kMaxNameChars)
        bad(tr("%1 is longer than %2 characters").arg(what).arg(kMaxNameChars));
    return t;
}

QString Loader::metaText(const char* key)
{
    const QVariant v = metaValue(key);
    if (v.typeId() != QMetaType::QString)
        bad(tr("project setting '%1' is not text").arg(QString::fromLatin1(key)));
    return v.toString();
}

double Loader::metaReal(const char* key, double lo, double hi)
{
    const QVariant v = metaValue(key);
    bool ok = false;
    const double d = v.toDouble(&ok);
    if (!ok || !std::isfinite(d) || d < lo || d > hi)
        bad(tr("project setting '%1' is %2, expected %3 to %4")
                .arg(QString::fromLatin1(key), v.toString())
                .arg(lo)
                .arg(hi));
    return d;
}

std::int64_t Loader::metaInt(const char* key, std::int64_t lo, std::int64_t hi)
{
    const QVariant v = metaValue(key);
    bool ok = false;
    const qlonglong i = v.toLongLong(&ok);
    // A fractional number is not rounded to the nearest integer (or text read as 0).
    if (v.typeId() != QMetaType::LongLong)
        ok = false;
    if (!ok || i < lo || i > hi)
        bad(tr("project setting '%1' is %2, expected %3 to %4").arg(QString::fromLatin1(key), v.toString()).arg(lo).arg(hi));
    return i;
}

void Loader::readMeta()
{
    Stmt s(m_db, "SELECT key, value FROM meta LIMIT 1000");
    while (s.step()) {
        QVariant v;
        switch (s.type(1)) {
        case SQLITE_INTEGER: v = QVariant(qlonglong(s.integer(1))); break;
        case SQLITE_FLOAT: v = QVariant(s.real(1)); break;
        case SQLITE_NULL:
            break;
        default:
            v = QVariant(s.text(1));
            if (v.toString().size() > kMaxSettingChars)
                bad(tr("project setting '%1' is longer than %2 characters")
                        .arg(s.text(0).left(100))
                        .arg(kMaxSettingChars));
            break;
        }
        m_meta[s.text(0)] = v;
    }
    ProjectSettings& st = m_doc.settings;
    st.name = metaText("name");
    st.fps = metaReal("fps", 1e-3, 1000.0);
    st.geometry.width = int(metaInt("width", 1, 16384));
    st.geometry.height = int(metaInt("height", 1, 16384));
    st.geometry.widthMm = metaReal("width_mm", 1e-3, 1e6);
    st.geometry.heightMm = metaReal("height_mm", 1e-3, 1e6);
    const QString substrate = metaText("substrate");
    const auto sub = sim::substrateFromId(substrate.toStdString());
    if (!sub)
        bad(tr("unknown substrate '%1'").arg(substrate));
    st.substrate = *sub;
    st.paperSeed = std::uint32_t(metaInt("paper_seed", 0, 0xffffffffLL));
    st.dryingSpeed = float(metaReal("drying_speed", 0.0, 100.0));
    st.dryingPaused = metaInt("drying_paused", 0, 1) != 0;
    st.pigmentSlotsPerLayer = int(metaInt("pigment_slots", 0, sim::kMaxPigmentSlots));
    m_doc.nextId = Id(metaInt("next_id", 1, std::int64_t(1) << 53));
    // Older files have none.
    if (auto it = m_meta.find(QStringLiteral("save_serial")); it != m_meta.end()) {
        m_doc.serial = metaText("save_serial");
        if (m_doc.serial.size() > 64)
            bad(tr("project setting 'save_serial' is longer than 64 characters"));
    }
    m_doc.serialPath = m_db.path();
    if (auto it = m_meta.find(QStringLiteral("brush_presets")); it != m_meta.end()) {
        QString why;
        if (it->second.typeId() != QMetaType::QString)
            bad(tr("project setting 'brush_presets' is not text"));
        if (!brushPresetsFromJson(it->second.toString(), st.brushPresets, &why))
            bad(tr("project setting 'brush_presets' %1").arg(why));
    }
}

void Loader::readPalette()
{
    Stmt s(m_db, "SELECT idx, name, k_r, k_g, k_b, s_r, s_g, s_b, density, staining, granulation FROM palette "
                 "ORDER BY idx LIMIT 257");
    while (s.step()) {
        checkRow(s, "palette", "ITRRRRRRRRR");
        if (s.integer(0) != std::int64_t(m_doc.settings.palette.size()))
            bad(tr("palette entry %1 is out of sequence").arg(s.integer(0)));
        if (m_doc.settings.palette.size() >= 256)
            bad(tr("the palette has more than 256 pigments"));
        sim::Pigment p;
        p.name = boundedText(s, 1, tr("the name of pigment %1").arg(s.integer(0))).toStdString();
        for (int c = 0; c < 3; ++c) {
            p.K[std::size_t(c)] = float(s.real(2 + c));
            p.S[std::size_t(c)] = float(s.real(5 + c));
        }
        p.density = float(s.real(8));
        p.staining = float(s.real(9));
        p.granulation = float(s.real(10));
        for (float v : {p.K[0], p.K[1], p.K[2], p.S[0], p.S[1], p.S[2], p.density, p.staining, p.granulation})
            if (!std::isfinite(v) || v < 0.0f || v > 1e6f)
                bad(tr("pigment '%1' has an invalid value %2").arg(QString::fromStdString(p.name)).arg(v));
        m_doc.settings.palette.push_back(std::move(p));
    }
}

void Loader::readGrids(const std::unordered_map<std::int64_t, bool>& uses)
{
    const int canvasChannels = sim::CanvasState::channelCountFor(m_doc.settings.pigmentSlotsPerLayer);
    Stmt s(m_db, "SELECT id, width, height, channels, planes FROM grids");
    std::int64_t count = 0;
    while (s.step()) {
        checkRow(s, "grids", "IIITB");
        if (++count > 10'000'000)
            bad(tr("too many canvas grids"));
        const std::int64_t id = s.integer(0);
        const auto use = uses.find(id);
        if (use == uses.end())
            continue; // unreferenced: harmless, dropped at the next save
        GridRow g;
        if (s.integer(1) != m_doc.settings.geometry.width || s.integer(2) != m_doc.settings.geometry.height)
            bad(tr("grid %1 is %2x%3 cells, the canvas is %4x%5")
                    .arg(id)
                    .arg(s.integer(1))
                    .arg(s.integer(2))
                    .arg(m_doc.settings.geometry.width)
                    .arg(m_doc.settings.geometry.height));
        g.width = int(s.integer(1));
        g.height = int(s.integer(2));
        g.channels = s.text(3).left(4096).split(QLatin1Char(','), Qt::SkipEmptyParts);
        if (g.channels.isEmpty() || g.channels.size() > 64)
            bad(tr("grid %1 has %2 channels").arg(id).arg(g.channels.size()));
        // Before its plane list is unpacked (a list of many channels of a large canvas is tens of
        // megabytes): a channel named twice is damage whatever the grid is for.
        for (int c = 1; c < int(g.channels.size()); ++c)
            if (g.channels.indexOf(g.channels[c]) < c)
                bad(tr("grid %1 lists channel '%2' twice").arg(id).arg(g.channels[c]));
        // And no more channels than its use has: the list's size grows with them.
        if (use->second && g.channels.size() > 1)
            bad(tr("grid %1 is a layer's mask but has %2 channels; a mask has one")
                    .arg(id)
                    .arg(g.channels.size()));
        if (!use->second && g.channels.size() > canvasChannels)
            bad(tr("grid %1 has %2 channels, more than the %3 a canvas of this project has")
                    .arg(id)
                    .arg(g.channels.size())
                    .arg(canvasChannels));
        g.tiles = std::size_t((g.width + sim::kTileSize - 1) / sim::kTileSize) *
                  std::size_t((g.height + sim::kTileSize - 1) / sim::kTileSize);
        const std::size_t expected = g.tiles * std::size_t(g.channels.size()) * kKeyBytes;
        const int stored = s.bytes(4);
        const unsigned long long declared = ZSTD_getFrameContentSize(s.blobData(4), std::size_t(stored));
        if (declared != expected)
            bad(tr("grid %1 has a damaged plane list (%2 bytes declared, %3 expected)")
                    .arg(id)
                    .arg(declared == ZSTD_CONTENTSIZE_ERROR || declared == ZSTD_CONTENTSIZE_UNKNOWN
                             ? QStringLiteral("?")
                             : QString::number(declared))
                    .arg(expected));
        g.packed = s.blob(4);
        m_grids.emplace(id, std::move(g));
    }
}

// Unpacked when needed and dropped after: all lists at once would double what the canvases take.
std::vector<Key> Loader::unpack(std::int64_t id, const GridRow& g)
{
    const std::size_t expected = g.tiles * std::size_t(g.channels.size()) * kKeyBytes;
    std::vector<Key> keys(g.tiles * std::size_t(g.channels.size()));
    const std::size_t n =
        ZSTD_decompress(keys.data(), expected, g.packed.constData(), std::size_t(g.packed.size()));
    if (ZSTD_isError(n) || n != expected)
        bad(tr("grid %1 has a damaged plane list").arg(id));
    return keys;
}

QString Loader::tileOf(std::int64_t gridId, const Key& key)
{
    const auto it = m_grids.find(gridId);
    if (it == m_grids.end())
        return {};
    const GridRow& g = it->second;
    const std::vector<Key> keys = unpack(gridId, g);
    const auto at = std::find(keys.begin(), keys.end(), key);
    if (at == keys.end())
        return {};
    const std::size_t i = std::size_t(at - keys.begin());
    const std::size_t channels = std::size_t(g.channels.size());
    const int tile = int(i / channels);
    const int tilesX = (g.width + sim::kTileSize - 1) / sim::kTileSize;
    return tr("tile (%1, %2), channel '%3'")
        .arg(tile % tilesX)
        .arg(tile / tilesX)
        .arg(g.channels[int(i % channels)]);
}

void Loader::readPlanes(const PlaceOf& placeOf)
{
    // A plane's errors name where it is used as well as its hash.
    auto badPlane = [&](const Key& key, const QString& what) {
        const QString place = placeOf(key);
        bad(place.isEmpty() ? what : tr("%1: %2").arg(place, what));
    };
    KeySet needed;
    for (const auto& [id, g] : m_grids)
        for (const Key& k : unpack(id, g))
            if (k != kEmptyKey)
                needed.insert(k);
    const std::int64_t total = std::int64_t(needed.size());
    struct Pending
    {
        Key key;
        QByteArray data;
        sim::PlanePtr plane;
        QString error;
    };
    std::vector<Pending> batch;
    std::int64_t done = 0;
    auto flush = [&] {
        QtConcurrent::blockingMap(batch, [](Pending& p) {
            if (std::size_t(p.data.size()) > kMaxStoredPlane) {
                p.error = tr("plane %1 is %2 bytes compressed, more than the %3 allowed")
                              .arg(hex(p.key))
                              .arg(p.data.size())
                              .arg(kMaxStoredPlane);
                return;
            }
            const unsigned long long declared = ZSTD_getFrameContentSize(p.data.constData(), std::size_t(p.data.size()));
            if (declared == ZSTD_CONTENTSIZE_ERROR) {
                p.error = tr("plane %1 is not compressed data").arg(hex(p.key));
                return;
            }
            if (declared != sim::kPlaneBytes) {
                p.error = tr("plane %1 declares %2 bytes uncompressed, expected %3")
                              .arg(hex(p.key))
                              .arg(declared == ZSTD_CONTENTSIZE_UNKNOWN ? QStringLiteral("unknown")
                                                                        : QString::number(declared))
                              .arg(sim::kPlaneBytes);
                return;
            }
            std::array<std::uint8_t, sim::kPlaneBytes> shuffled;
            const std::size_t n =
                ZSTD_decompress(shuffled.data(), shuffled.size(), p.data.constData(), std::size_t(p.data.size()));
            if (ZSTD_isError(n) || n != sim::kPlaneBytes) {
                p.error = tr("plane %1 cannot be decompressed: %2")
                              .arg(hex(p.key), ZSTD_isError(n) ? QString::fromUtf8(ZSTD_getErrorName(n))
                                                               : tr("short data"));
                return;
            }
            auto plane = std::make_shared<sim::Plane>();
            auto* dst = reinterpret_cast<std::uint8_t*>(plane->data());
            for (int i = 0; i < sim::kTileCells; ++i)
                for (int b = 0; b < 4; ++b)
                    dst[i * 4 + b] = shuffled[std::size_t(b * sim::kTileCells + i)];
            if (keyOf(*plane) != p.key) {
                p.error = tr("plane %1 is damaged (its content does not match its hash)").arg(hex(p.key));
                return;
            }
            p.plane = std::move(plane);
        });
        for (auto& p : batch) {
            if (!p.error.isEmpty())
                badPlane(p.key, p.error);
            m_planes.emplace(p.key, std::move(p.plane));
        }
        done += std::int64_t(batch.size());
        batch.clear();
        if (m_progress && !m_progress(done, total))
            throw Cancelled{};
    };
    Stmt s(m_db, "SELECT hash, codec, data FROM planes");
    while (s.step()) {
        checkRow(s, "planes", "BIB");
        if (s.bytes(0) != kKeyBytes)
            bad(tr("a plane has a %1-byte key, expected %2").arg(s.bytes(0)).arg(kKeyBytes));
        Key k;
        std::memcpy(k.data(), s.blobData(0), kKeyBytes);
        if (!needed.count(k))
            continue; // unreferenced: harmless, dropped at the next save
        if (s.integer(1) != kCodecShuffledZstd)
            badPlane(k, tr("plane %1 uses unknown codec %2").arg(hex(k)).arg(s.integer(1)));
        if (std::size_t(s.bytes(2)) > kMaxStoredPlane)
            badPlane(k, tr("plane %1 is %2 bytes compressed, more than the %3 allowed")
                            .arg(hex(k))
                            .arg(s.bytes(2))
                            .arg(kMaxStoredPlane));
        batch.push_back({k, s.blob(2), nullptr, {}});
        if (batch.size() >= 512)
            flush();
    }
    flush();
}

sim::TiledGrid Loader::buildGrid(std::int64_t gridId, int channelCount, bool canvas, const QString& owner)
{
    auto it = m_grids.find(gridId);
    if (it == m_grids.end())
        bad(tr("%1 refers to grid %2, which does not exist").arg(owner).arg(gridId));
    const GridRow& g = it->second;
    sim::TiledGrid grid(g.width, g.height, channelCount);
    std::vector<int> map(std::size_t(g.channels.size()));
    for (int c = 0; c < int(g.channels.size()); ++c) {
        const QString& name = g.channels[c];
        int ch = -1;
        if (canvas) {
            ch = sim::CanvasState::channelFromName(name.toStdString());
        } else if (name == QLatin1String("mask")) {
            ch = 0;
        }
        if (ch < 0 || ch >= channelCount)
            bad(tr("grid %1 has unknown channel '%2'").arg(gridId).arg(name));
        if (std::find(map.begin(), map.begin() + c, ch) != map.begin() + c)
            bad(tr("grid %1 lists channel '%2' twice").arg(gridId).arg(name));
        map[std::size_t(c)] = ch;
    }
    // Every save lists all the channels of a canvas (or the mask's one): a missing one is
    // damage, not paint that was never there. Except the dried impasto volume in files older
    // than schema 3 (it came after the first release): they have none, and none is right for them.
    const bool dryVolumeOptional = canvas && m_schema < 3;
    if (int(map.size()) != channelCount)
        for (int ch = 0; ch < channelCount; ++ch)
            if (std::find(map.begin(), map.end(), ch) == map.end() &&
                !(dryVolumeOptional && ch == int(sim::Channel::DryVolume)))
                bad(tr("grid %1 lacks channel '%2'")
                        .arg(gridId)
                        .arg(canvas ? QString::fromStdString(sim::CanvasState::channelName(ch))
                                    : QStringLiteral("mask")));
    const int tiles = grid.tileCount();
    const std::vector<Key> keys = unpack(gridId, g);
    for (int t = 0; t < tiles; ++t)
        for (int c = 0; c < int(map.size()); ++c) {
            const Key& k = keys[std::size_t(t) * map.size() + std::size_t(c)];
            if (k == kEmptyKey)
                continue;
            auto p = m_planes.find(k);
            if (p == m_planes.end())
                bad(tr("plane %1 of %2 is missing").arg(hex(k), owner));
            grid.setPlane(t, map[std::size_t(c)], p->second);
        }
    return grid;
}

DocumentSnapshot Loader::run()
{
    readMeta();
    readPalette();

    // Structure, checked for dangling references and duplicates on the way in.
    std::map<std::int64_t, std::size_t> sceneIndex;
    {
        Stmt s(m_db, "SELECT id, name FROM scenes ORDER BY ord, id");
        while (s.step()) {
            checkRow(s, "scenes", "IT");
            if (m_doc.scenes.size() >= 10000)
                bad(tr("more than 10000 scenes"));
            Scene sc;
            sc.id = Id(s.integer(0));
            sc.name = boundedText(s, 1, tr("the name of scene %1").arg(s.integer(0)));
            if (sceneIndex.count(s.integer(0)))
                bad(tr("scene id %1 is used twice").arg(s.integer(0)));
            sceneIndex[s.integer(0)] = m_doc.scenes.size();
            m_doc.scenes.push_back(std::move(sc));
        }
    }
    if (m_doc.scenes.empty())
        bad(tr("the project has no scene"));
    std::map<std::int64_t, Shot*> shots;
    {
        Stmt s(m_db, "SELECT id, scene_id, name, ref_data, ref_name, ref_opacity, ref_above, guides FROM shots ORDER BY ord, id");
        std::vector<std::pair<std::int64_t, Shot>> rows;
        while (s.step()) {
            checkRow(s, "shots", "IITbtri?");
            if (rows.size() >= 100000)
                bad(tr("more than 100000 shots"));
            Shot sh;
            sh.id = Id(s.integer(0));
            sh.name = boundedText(s, 2, tr("the name of shot %1").arg(s.integer(0)));
            if (s.type(3) == SQLITE_BLOB) {
                if (s.bytes(3) > kMaxReferenceBytes)
                    bad(tr("the reference image of shot %1 is larger than 512 MB").arg(s.integer(0)));
                sh.reference.data = s.blob(3);
            }
            sh.reference.sourceName =
                boundedText(s, 4, tr("the reference image name of shot %1").arg(s.integer(0)));
            sh.reference.opacity = s.type(5) == SQLITE_NULL ? 0.5f : float(s.real(5));
            if (!(sh.reference.opacity >= 0.0f && sh.reference.opacity <= 1.0f))
                bad(tr("shot %1 has reference opacity %2, expected 0 to 1").arg(s.integer(0)).arg(sh.reference.opacity));
            sh.reference.above = flag(s, 6, "shots");
            if (s.type(7) != SQLITE_NULL) {
                if (s.bytes(7) > kMaxGuidesBytes)
                    bad(tr("the guides of shot %1 are larger than 64 MB").arg(s.integer(0)));
                QString why;
                if (!guidesFromJson(s.blob(7), sh.guides, &why))
                    bad(tr("shot %1: %2").arg(s.integer(0)).arg(why));
            }
            if (!sceneIndex.count(s.integer(1)))
                bad(tr("shot %1 belongs to scene %2, which does not exist").arg(s.integer(0)).arg(s.integer(1)));
            rows.emplace_back(s.integer(1), std::move(sh));
        }
        for (auto& [sceneId, sh] : rows)
            m_doc.scenes[sceneIndex[sceneId]].shots.push_back(std::move(sh));
        for (auto& sc : m_doc.scenes) {
            if (sc.shots.empty())
                bad(tr("scene %1 has no shot").arg(sc.id));
            for (auto& sh : sc.shots) {
                // A file may declare its tables without keys: two shots of one id would share
                // the frames and layers meant for one (the other left empty).
                if (shots.count(std::int64_t(sh.id)))
                    bad(tr("shot id %1 is used twice").arg(sh.id));
                shots[std::int64_t(sh.id)] = &sh;
            }
        }
    }
    std::map<std::int64_t, std::pair<Shot*, std::size_t>> layers;
    struct PendingMask
    {
        Shot* shot;
        std::size_t layer;
        std::int64_t grid;
        std::int64_t layerId;
    };
    std::vector<PendingMask> masks;
    {
        Stmt s(m_db, "SELECT id, shot_id, name, medium, visible, locked, opacity, drying_speed, permanently_wet, "
                     "slots, mask_grid, mask_enabled, mask_inverted FROM layers ORDER BY ord, id");
        std::int64_t count = 0;
        while (s.step()) {
            checkRow(s, "layers", "IITTIIRRITiII");
            if (++count > 1000000)
                bad(tr("too many layers"));
            const std::int64_t id = s.integer(0);
            auto sh = shots.find(s.integer(1));
            if (sh == shots.end())
                bad(tr("layer %1 belongs to shot %2, which does not exist").arg(id).arg(s.integer(1)));
            if (sh->second->layers.size() >= 256)
                bad(tr("shot %1 has more than 256 layers").arg(s.integer(1)));
            Layer l;
            l.id = Id(id);
            l.name = boundedText(s, 2, tr("the name of layer %1").arg(id));
            const auto medium = sim::mediumFromId(s.text(3).toStdString());
            if (!medium)
                bad(tr("layer %1 has unknown medium '%2'").arg(id).arg(s.text(3)));
            l.medium = *medium;
            l.visible = flag(s, 4, "layers");
            l.locked = flag(s, 5, "layers");
            l.opacity = float(s.real(6));
            l.dryingSpeed = float(s.real(7));
            if (!(l.opacity >= 0.0f && l.opacity <= 1.0f))
                bad(tr("layer %1 has opacity %2, expected 0 to 1").arg(id).arg(l.opacity));
            if (!(l.dryingSpeed >= 0.0f && l.dryingSpeed <= 100.0f))
                bad(tr("layer %1 has drying speed %2, expected 0 to 100").arg(id).arg(l.dryingSpeed));
            l.permanentlyWet = flag(s, 8, "layers");
            const QStringList slots = boundedText(s, 9, tr("the pigment slots of layer %1").arg(id))
                                          .split(QLatin1Char(','), Qt::SkipEmptyParts);
            if (slots.size() != m_doc.settings.pigmentSlotsPerLayer)
                bad(tr("layer %1 has %2 pigment slots, the project %3").arg(id).arg(slots.size()).arg(m_doc.settings.pigmentSlotsPerLayer));
            for (const QString& slot : slots) {
                bool ok = false;
                const int p = slot.toInt(&ok);
                if (!ok || p < -1 || p >= int(m_doc.settings.palette.size()))
                    bad(tr("layer %1 refers to pigment %2, which is not in the palette").arg(id).arg(slot));
                l.pigmentSlots.push_back(p);
            }
            if (s.type(10) != SQLITE_NULL)
                masks.push_back({sh->second, sh->second->layers.size(), s.integer(10), id});
            l.maskEnabled = flag(s, 11, "layers");
            l.maskInverted = flag(s, 12, "layers");
            if (layers.count(id))
                bad(tr("layer id %1 is used twice").arg(id));
            layers[id] = {sh->second, sh->second->layers.size()};
            sh->second->layers.push_back(std::move(l));
        }
    }
    std::map<std::int64_t, std::pair<Shot*, std::size_t>> frames;
    {
        Stmt s(m_db, "SELECT id, shot_id, hold, is_key, key_label, input FROM frames ORDER BY ord, id");
        std::int64_t count = 0;
        while (s.step()) {
            checkRow(s, "frames", "IIIItb");
            if (++count > 10000000)
                bad(tr("too many frames"));
            const std::int64_t id = s.integer(0);
            auto sh = shots.find(s.integer(1));
            if (sh == shots.end())
                bad(tr("frame %1 belongs to shot %2, which does not exist").arg(id).arg(s.integer(1)));
            Frame f;
            f.id = Id(id);
            f.hold = int(std::clamp<std::int64_t>(s.integer(2), -1, 1001));
            if (f.hold < 1 || f.hold > 1000)
                bad(tr("frame %1 has hold %2, expected 1 to 1000").arg(id).arg(s.integer(2)));
            f.isKey = flag(s, 3, "frames");
            f.keyLabel = boundedText(s, 4, tr("the key label of frame %1").arg(id));
            if (s.type(5) == SQLITE_BLOB) {
                if (s.bytes(5) > kMaxInputBytes)
                    bad(tr("the recorded input of frame %1 is larger than 256 MB").arg(id));
                f.recordedInput = s.blob(5);
            }
            if (frames.count(id))
                bad(tr("frame id %1 is used twice").arg(id));
            f.canvases.resize(sh->second->layers.size());
            frames[id] = {sh->second, sh->second->frames.size()};
            sh->second->frames.push_back(std::move(f));
        }
    }
    for (const auto& [id, shot] : shots) {
        if (shot->frames.empty())
            bad(tr("shot %1 has no frame").arg(id));
        if (shot->layers.empty())
            bad(tr("shot %1 has no layer").arg(id));
    }
    // What the canvases cost before any paint (a plane table per frame and layer, however many
    // of its tiles are empty): a small file can declare more than the machine holds, and
    // building it would take all of the memory before failing. Refused first.
    {
        double need = 0.0;
        for (const auto& [id, shot] : shots)
            need += Project::emptyProjectBytes(m_doc.settings, 1, 1, int(shot->frames.size()),
                                               int(shot->layers.size()));
        const double ram = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
        if (ram > 0.0 && need > ram)
            bad(tr("its canvases would take about %1 GiB of memory before any paint, more than this "
                   "machine's %2 GiB")
                    .arg(need / (1024.0 * 1024.0 * 1024.0), 0, 'f', 1)
                    .arg(ram / (1024.0 * 1024.0 * 1024.0), 0, 'f', 1));
    }

    // The grids the masks and canvases refer to, and nothing else: a grid row's plane list may
    // be large however small the file is.
    {
        std::unordered_map<std::int64_t, bool> uses;
        for (const PendingMask& m : masks)
            uses.emplace(m.grid, true);
        Stmt s(m_db, "SELECT grid_id FROM canvases");
        while (s.step()) {
            if (s.type(0) != SQLITE_INTEGER)
                continue; // refused below, with the row it is in
            if (const auto it = uses.find(s.integer(0)); it != uses.end() && it->second)
                bad(tr("grid %1 is a layer's mask and also a canvas").arg(s.integer(0)));
            uses.emplace(s.integer(0), false);
        }
        readGrids(uses);
    }
    readPlanes([&](const Key& key) {
        for (const PendingMask& m : masks)
            if (const QString tile = tileOf(m.grid, key); !tile.isEmpty())
                return tr("shot '%1', the mask of layer '%2', %3")
                    .arg(m.shot->name, m.shot->layers[m.layer].name, tile);
        Stmt s(m_db, "SELECT frame_id, layer_id, grid_id FROM canvases ORDER BY frame_id, layer_id");
        while (s.step()) {
            if (s.type(0) != SQLITE_INTEGER || s.type(1) != SQLITE_INTEGER || s.type(2) != SQLITE_INTEGER)
                continue; // refused below, with the row it is in
            const auto f = frames.find(s.integer(0));
            const auto l = layers.find(s.integer(1));
            if (f == frames.end() || l == layers.end())
                continue;
            if (const QString tile = tileOf(s.integer(2), key); !tile.isEmpty())
                return tr("shot '%1', frame %2, layer '%3', %4")
                    .arg(f->second.first->name)
                    .arg(f->second.second + 1)
                    .arg(l->second.first->layers[l->second.second].name, tile);
        }
        return QString();
    });
    for (const PendingMask& m : masks)
        m.shot->layers[m.layer].mask = buildGrid(m.grid, 1, false, tr("the mask of layer %1").arg(m.layerId));

    const int channels = sim::CanvasState::channelCountFor(m_doc.settings.pigmentSlotsPerLayer);
    std::int64_t canvasRows = 0;
    {
        Stmt s(m_db, "SELECT frame_id, layer_id, grid_id FROM canvases");
        while (s.step()) {
            checkRow(s, "canvases", "III");
            ++canvasRows;
            auto f = frames.find(s.integer(0));
            if (f == frames.end())
                bad(tr("a canvas refers to frame %1, which does not exist").arg(s.integer(0)));
            auto l = layers.find(s.integer(1));
            if (l == layers.end())
                bad(tr("a canvas of frame %1 refers to layer %2, which does not exist").arg(s.integer(0)).arg(s.integer(1)));
            if (l->second.first != f->second.first)
                bad(tr("frame %1 and layer %2 belong to different shots").arg(s.integer(0)).arg(s.integer(1)));
            Frame& frame = f->second.first->frames[f->second.second];
            sim::CanvasState state(m_doc.settings.geometry.width, m_doc.settings.geometry.height,
                                   m_doc.settings.pigmentSlotsPerLayer);
            state.grid() = buildGrid(s.integer(2), channels, true,
                                     tr("grid %1 (frame %2, layer %3)").arg(s.integer(2)).arg(s.integer(0)).arg(s.integer(1)));
            frame.canvases[l->second.second] = std::move(state);
        }
    }
    for (const auto& [fid, loc] : frames) {
        const Frame& frame = loc.first->frames[loc.second];
        for (std::size_t l = 0; l < frame.canvases.size(); ++l)
            if (frame.canvases[l].isNull())
                bad(tr("frame %1 has no canvas for layer %2").arg(fid).arg(loc.first->layers[l].id));
    }
    // Ids must stay unique when the project allocates new ones.
    Id maxId = 0;
    for (const auto& sc : m_doc.scenes) {
        maxId = std::max(maxId, sc.id);
        for (const auto& sh : sc.shots) {
            maxId = std::max(maxId, sh.id);
            for (const auto& l : sh.layers)
                maxId = std::max(maxId, l.id);
            for (const auto& f : sh.frames)
                maxId = std::max(maxId, f.id);
        }
    }
    if (m_doc.nextId <= maxId)
        bad(tr("project setting 'next_id' is %1, but id %2 is in use").arg(m_doc.nextId).arg(maxId));
    return std::move(m_doc);
}

DocumentSnapshot openAndRead(const QString& path, const ProjectStore::Progress& progress)
{
    preflight(path);
    const bool writable = QFileInfo(path).isWritable();
    // Read-write when we may: SQLite rolls back an interrupted save's hot journal on open.
    Db file(path, writable ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY, Activity::Open);
    const std::int64_t appId = file.pragmaInt("PRAGMA application_id");
    if (std::uint32_t(appId) != ProjectStore::kApplicationId)
        fail(tr("%1: not an Underglass project (application id 0x%2)")
                 .arg(path, QString::number(std::uint32_t(appId), 16).rightJustified(8, QLatin1Char('0'))));
    const std::int64_t version = file.pragmaInt("PRAGMA user_version");
    if (version > ProjectStore::kSchemaVersion)
        fail(tr("%1: written by a newer Underglass (schema %2); this version reads schemas %3 to %4")
                 .arg(path)
                 .arg(version)
                 .arg(ProjectStore::kOldestSchema)
                 .arg(ProjectStore::kSchemaVersion));
    if (version < ProjectStore::kOldestSchema)
        fail(tr("%1: not an Underglass project (schema %2)").arg(path).arg(version));
    if (version == ProjectStore::kSchemaVersion) {
        file.exec("BEGIN");
        Loader loader(file, version, progress);
        DocumentSnapshot doc = loader.run();
        file.exec("COMMIT");
        return doc;
    }
    // An older schema: migrate a copy in memory; the file itself changes at the next save.
    sqlite3* mem = nullptr;
    sqlite3_open(":memory:", &mem);
    Db copy(mem, path, Activity::Open);
    sqlite3_backup* b = sqlite3_backup_init(mem, "main", file.handle(), "main");
    if (!b || sqlite3_backup_step(b, -1) != SQLITE_DONE) {
        sqlite3_backup_finish(b);
        copy.raise();
    }
    sqlite3_backup_finish(b);
    migrate(copy, version);
    Loader loader(copy, version, progress);
    return loader.run();
}

// --- saving ----------------------------------------------------------------------------

void writeMeta(Db& db, const DocumentSnapshot& doc, const QString& serial)
{
    Stmt s(db, "INSERT INTO meta(key, value) VALUES(?, ?)");
    const ProjectSettings& st = doc.settings;
    auto put = [&](const char* key, auto value) {
        s.bind(1, QString::fromLatin1(key)).bind(2, value);
        s.run();
    };
    put("name", st.name);
    put("fps", st.fps);
    put("width", std::int64_t(st.geometry.width));
    put("height", std::int64_t(st.geometry.height));
    put("width_mm", st.geometry.widthMm);
    put("height_mm", st.geometry.heightMm);
    put("substrate", QString::fromLatin1(sim::substrateId(st.substrate).data()));
    put("paper_seed", std::int64_t(st.paperSeed));
    put("drying_speed", double(st.dryingSpeed));
    put("drying_paused", std::int64_t(st.dryingPaused));
    put("pigment_slots", std::int64_t(st.pigmentSlotsPerLayer));
    put("next_id", std::int64_t(doc.nextId));
    if (st.brushPresets.size() > std::size_t(kMaxBrushPresets))
        fail(tr("the project has %1 brush presets; at most %2 can be saved").arg(st.brushPresets.size()).arg(kMaxBrushPresets));
    const QString presets = brushPresetsToJson(st.brushPresets);
    if (presets.size() > kMaxSettingChars)
        fail(tr("the brush presets are %1 characters long, more than the %2 a project holds")
                 .arg(presets.size())
                 .arg(kMaxSettingChars));
    put("brush_presets", presets);
    put("app_version", QCoreApplication::applicationVersion());
    put("save_serial", serial);
}

// Whether two paths name one file (links resolved where the file exists).
bool sameFile(const QString& a, const QString& b)
{
    const QFileInfo fa(a), fb(b);
    if (fa.absoluteFilePath() == fb.absoluteFilePath())
        return true;
    const QString ca = fa.canonicalFilePath();
    return !ca.isEmpty() && ca == fb.canonicalFilePath();
}

// The file's save serial; empty when it has none (written before serials, or never saved).
QString fileSerial(Db& db)
{
    if (!db.pragmaInt("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'"))
        return {};
    Stmt s(db, "SELECT value FROM meta WHERE key = 'save_serial'");
    return s.step() && s.type(0) == SQLITE_TEXT ? s.text(0) : QString();
}

class Saver
{
public:
    Saver(Db& db, const DocumentSnapshot& doc, const ProjectStore::Progress& progress, ProjectStore::Result& result)
        : m_db(db), m_doc(doc), m_progress(progress), m_result(result)
    {
    }
    void run();

private:
    std::int64_t addGrid(const sim::TiledGrid& grid, const QStringList& channelNames);
    void writePlanes();

    Db& m_db;
    const DocumentSnapshot& m_doc;
    const ProjectStore::Progress& m_progress;
    ProjectStore::Result& m_result;
    std::int64_t m_nextGrid = 1;
    std::unique_ptr<Stmt> m_gridInsert;
    KeySet m_inFile;
    KeySet m_referenced;
    std::vector<std::pair<Key, sim::PlanePtr>> m_new;
};

std::int64_t Saver::addGrid(const sim::TiledGrid& grid, const QStringList& channelNames)
{
    const int tiles = grid.tileCount();
    const int channels = grid.channels();
    std::vector<Key> keys(std::size_t(tiles) * std::size_t(channels), kEmptyKey);
    for (int t = 0; t < tiles; ++t)
        for (int c = 0; c < channels; ++c) {
            const sim::PlanePtr& p = grid.planePtr(t, c);
            if (!p)
                continue;
            const Key k = keyOf(*p);
            keys[std::size_t(t) * std::size_t(channels) + std::size_t(c)] = k;
            if (m_referenced.insert(k).second && !m_inFile.count(k))
                m_new.emplace_back(k, p);
        }
    const std::size_t raw = keys.size() * kKeyBytes;
    QByteArray packed(int(ZSTD_compressBound(raw)), Qt::Uninitialized);
    const std::size_t n = ZSTD_compress(packed.data(), std::size_t(packed.size()), keys.data(), raw, 3);
    if (ZSTD_isError(n))
        fail(tr("cannot compress canvas data: %1").arg(QString::fromUtf8(ZSTD_getErrorName(n))));
    packed.truncate(int(n));
    const std::int64_t id = m_nextGrid++;
    m_gridInsert->bind(1, id)
        .bind(2, std::int64_t(grid.width()))
        .bind(3, std::int64_t(grid.height()))
        .bind(4, channelNames.join(QLatin1Char(',')))
        .bind(5, packed);
    m_gridInsert->run();
    return id;
}

void Saver::writePlanes()
{
    Stmt ins(m_db, "INSERT INTO planes(hash, codec, data) VALUES(?, ?, ?)");
    const std::int64_t total = std::int64_t(m_new.size());
    std::int64_t done = 0;
    constexpr std::size_t kBatch = 256;
    std::vector<QByteArray> packed;
    for (std::size_t start = 0; start < m_new.size(); start += kBatch) {
        const std::size_t end = std::min(m_new.size(), start + kBatch);
        packed.assign(end - start, QByteArray());
        std::vector<std::size_t> idx(end - start);
        std::iota(idx.begin(), idx.end(), start);
        QtConcurrent::blockingMap(idx, [&](std::size_t i) { packed[i - start] = compressPlane(*m_new[i].second); });
        for (std::size_t i = start; i < end; ++i) {
            const QByteArray& data = packed[i - start];
            ins.bindStatic(1, m_new[i].first.data(), kKeyBytes)
                .bind(2, std::int64_t(kCodecShuffledZstd))
                .bindStatic(3, data.constData(), int(data.size()));
            ins.run();
            m_result.rawBytes += std::int64_t(sim::kPlaneBytes);
            m_result.storedBytes += data.size();
        }
        done = std::int64_t(end);
        if (m_progress && !m_progress(done, total))
            throw Cancelled{};
    }
    m_result.planesWritten = total;
}

// Refuses a document with a text or data longer than a load accepts, before anything is written.
void checkSizes(const DocumentSnapshot& doc, const QString& path)
{
    auto check = [&](const QString& text, int limit, const QString& what) {
        if (text.size() > limit)
            fail(tr("%1: %2 is %3 characters long, more than the %4 a project holds")
                     .arg(path, what)
                     .arg(text.size())
                     .arg(limit));
    };
    auto checkBytes = [&](qsizetype bytes, qsizetype limit, const QString& what) {
        if (bytes > limit)
            fail(tr("%1: %2 is %3 MB, more than the %4 MB a project holds")
                     .arg(path, what)
                     .arg(bytes >> 20)
                     .arg(limit >> 20));
    };
    for (const Scene& sc : doc.scenes)
        for (const Shot& sh : sc.shots) {
            checkBytes(sh.reference.data.size(), kMaxReferenceBytes,
                       tr("the reference image of shot '%1'").arg(sh.name.left(40)));
            if (!sh.guides.empty())
                checkBytes(guidesToJson(sh.guides).size(), kMaxGuidesBytes,
                           tr("the guides of shot '%1'").arg(sh.name.left(40)));
            for (const Frame& f : sh.frames)
                checkBytes(f.recordedInput.size(), kMaxInputBytes,
                           tr("the recorded input of a frame of shot '%1'").arg(sh.name.left(40)));
        }
    check(doc.settings.name, kMaxSettingChars, tr("the project's name"));
    for (const sim::Pigment& p : doc.settings.palette)
        check(QString::fromStdString(p.name), kMaxNameChars, tr("a pigment's name"));
    for (const Scene& sc : doc.scenes) {
        check(sc.name, kMaxNameChars, tr("the name of scene '%1'").arg(sc.name.left(40)));
        for (const Shot& sh : sc.shots) {
            check(sh.name, kMaxNameChars, tr("the name of shot '%1'").arg(sh.name.left(40)));
            check(sh.reference.sourceName, kMaxNameChars,
                  tr("the reference image name of shot '%1'").arg(sh.name.left(40)));
            for (const Layer& l : sh.layers)
                check(l.name, kMaxNameChars, tr("the name of layer '%1'").arg(l.name.left(40)));
            for (const Frame& f : sh.frames)
                check(f.keyLabel, kMaxNameChars, tr("a key label of shot '%1'").arg(sh.name.left(40)));
        }
    }
}

void Saver::run()
{
    {
        Stmt s(m_db, "SELECT hash FROM planes");
        while (s.step())
            if (s.bytes(0) == kKeyBytes) {
                Key k;
                std::memcpy(k.data(), s.blobData(0), kKeyBytes);
                m_inFile.insert(k);
            }
    }
    m_db.exec("DELETE FROM meta; DELETE FROM palette; DELETE FROM scenes; DELETE FROM shots; DELETE FROM layers;"
              "DELETE FROM frames; DELETE FROM canvases; DELETE FROM grids;");
    writeMeta(m_db, m_doc, m_result.serial);
    {
        Stmt s(m_db, "INSERT INTO palette VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
        for (std::size_t i = 0; i < m_doc.settings.palette.size(); ++i) {
            const sim::Pigment& p = m_doc.settings.palette[i];
            s.bind(1, std::int64_t(i)).bind(2, QString::fromStdString(p.name));
            for (int c = 0; c < 3; ++c) {
                s.bind(3 + c, double(p.K[std::size_t(c)]));
                s.bind(6 + c, double(p.S[std::size_t(c)]));
            }
            s.bind(9, double(p.density)).bind(10, double(p.staining)).bind(11, double(p.granulation));
            s.run();
        }
    }
    m_gridInsert = std::make_unique<Stmt>(m_db, "INSERT INTO grids(id, width, height, channels, planes) VALUES(?, ?, ?, ?, ?)");
    const int channels = sim::CanvasState::channelCountFor(m_doc.settings.pigmentSlotsPerLayer);
    QStringList canvasChannels;
    for (int c = 0; c < channels; ++c)
        canvasChannels << QString::fromStdString(sim::CanvasState::channelName(c));
    const QStringList maskChannels{QStringLiteral("mask")};

    Stmt scene(m_db, "INSERT INTO scenes(id, ord, name) VALUES(?, ?, ?)");
    Stmt shot(m_db, "INSERT INTO shots(id, scene_id, ord, name, ref_data, ref_name, ref_opacity, ref_above, guides) "
                    "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
    Stmt layer(m_db, "INSERT INTO layers(id, shot_id, ord, name, medium, visible, locked, opacity, drying_speed, "
                     "permanently_wet, slots, mask_grid, mask_enabled, mask_inverted) "
                     "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    Stmt frame(m_db, "INSERT INTO frames(id, shot_id, ord, hold, is_key, key_label, input) VALUES(?, ?, ?, ?, ?, ?, ?)");
    Stmt canvas(m_db, "INSERT INTO canvases(frame_id, layer_id, grid_id) VALUES(?, ?, ?)");
    for (std::size_t si = 0; si < m_doc.scenes.size(); ++si) {
        const Scene& sc = m_doc.scenes[si];
        scene.bind(1, std::int64_t(sc.id)).bind(2, std::int64_t(si)).bind(3, sc.name);
        scene.run();
        for (std::size_t hi = 0; hi < sc.shots.size(); ++hi) {
            const Shot& sh = sc.shots[hi];
            shot.bind(1, std::int64_t(sh.id)).bind(2, std::int64_t(sc.id)).bind(3, std::int64_t(hi)).bind(4, sh.name);
            if (!sh.reference.data.isEmpty())
                shot.bind(5, sh.reference.data);
            shot.bind(6, sh.reference.sourceName).bind(7, double(sh.reference.opacity)).bind(8, std::int64_t(sh.reference.above));
            if (!sh.guides.empty())
                shot.bind(9, QString::fromUtf8(guidesToJson(sh.guides)));
            shot.run();
            for (std::size_t li = 0; li < sh.layers.size(); ++li) {
                const Layer& l = sh.layers[li];
                QStringList slots;
                for (int p : l.pigmentSlots)
                    slots << QString::number(p);
                layer.bind(1, std::int64_t(l.id))
                    .bind(2, std::int64_t(sh.id))
                    .bind(3, std::int64_t(li))
                    .bind(4, l.name)
                    .bind(5, QString::fromLatin1(sim::mediumId(l.medium).data()))
                    .bind(6, std::int64_t(l.visible))
                    .bind(7, std::int64_t(l.locked))
                    .bind(8, double(l.opacity))
                    .bind(9, double(l.dryingSpeed))
                    .bind(10, std::int64_t(l.permanentlyWet))
                    .bind(11, slots.join(QLatin1Char(',')));
                if (!l.mask.isNull())
                    layer.bind(12, addGrid(l.mask, maskChannels));
                layer.bind(13, std::int64_t(l.maskEnabled)).bind(14, std::int64_t(l.maskInverted));
                layer.run();
            }
            for (std::size_t fi = 0; fi < sh.frames.size(); ++fi) {
                const Frame& f = sh.frames[fi];
                frame.bind(1, std::int64_t(f.id))
                    .bind(2, std::int64_t(sh.id))
                    .bind(3, std::int64_t(fi))
                    .bind(4, std::int64_t(f.hold))
                    .bind(5, std::int64_t(f.isKey))
                    .bind(6, f.keyLabel);
                if (!f.recordedInput.isEmpty())
                    frame.bind(7, f.recordedInput);
                frame.run();
                for (std::size_t li = 0; li < f.canvases.size() && li < sh.layers.size(); ++li) {
                    const std::int64_t g = addGrid(f.canvases[li].grid(), canvasChannels);
                    canvas.bind(1, std::int64_t(f.id)).bind(2, std::int64_t(sh.layers[li].id)).bind(3, g);
                    canvas.run();
                }
            }
        }
    }
    m_result.planesReused = std::int64_t(m_referenced.size() - m_new.size());
    // A cancel asked for while the document was written still stops this save.
    if (m_progress && !m_progress(0, std::int64_t(m_new.size())))
        throw Cancelled{};
    writePlanes();
    // Drop planes no grid refers to any more.
    Stmt del(m_db, "DELETE FROM planes WHERE hash = ?");
    for (const Key& k : m_inFile)
        if (!m_referenced.count(k)) {
            del.bindStatic(1, k.data(), kKeyBytes);
            del.run();
        }
}

template <typename F> ProjectStore::Result guarded(const QString& path, F&& body)
{
    ProjectStore::Result r;
    try {
        body(r);
        r.ok = true;
    } catch (const StoreError& e) {
        r.error = e.message;
    } catch (const Cancelled&) {
        r.cancelled = true;
        r.error = tr("cancelled");
    } catch (const std::bad_alloc&) {
        r.error = tr("%1: not enough memory for this project").arg(path);
    } catch (const std::exception& e) {
        r.error = QString::fromUtf8(e.what());
    }
    if (!r.ok)
        r.serial.clear();
    return r;
}

} // namespace

DocumentSnapshot ProjectStore::snapshot(const Project& project)
{
    return {project.settings(), project.scenes(), project.nextId(), project.saveSerial(), project.filePath()};
}

ProjectStore::Result ProjectStore::save(Project& project, const QString& path, const Progress& progress,
                                        SaveMode mode)
{
    Result r = save(snapshot(project), path, progress, mode);
    // Into its own file, or a first save of a project that has none yet (whose caller may make
    // `path` its file next): the serial now on disk is the one the project knows.
    if (r.ok && (project.filePath().isEmpty() || sameFile(path, project.filePath())))
        project.setSaveSerial(r.serial);
    return r;
}

ProjectStore::Result ProjectStore::save(const DocumentSnapshot& doc, const QString& path,
                                        const Progress& progress, SaveMode mode)
{
    return guarded(path, [&](Result& r) {
        checkSizes(doc, path);
        // Replace (and a first save) write the file a link points to, not a file in the link's place.
        QString dest = path;
        if (mode == SaveMode::Replace || !QFileInfo::exists(path)) {
            const QFileInfo link(path);
            if (link.isSymLink()) {
                dest = link.canonicalFilePath();
                if (dest.isEmpty()) // a dangling link: the file it names is created
                    dest = link.symLinkTarget();
            }
        }
        const bool replacing = mode == SaveMode::Replace && QFileInfo::exists(dest);
        if (replacing && QFileInfo(dest).isDir())
            fail(tr("%1: is a folder, not a project file").arg(path));
        const bool existing = !replacing && QFileInfo::exists(dest);
        if (existing)
            preflight(path);
        if (!existing) {
            // Named here, with the path asked for (SQLite would name its temporary file, and
            // say only "unable to open database file").
            const QFileInfo folder(QFileInfo(dest).absolutePath());
            if (!folder.isDir())
                fail(tr("%1: the folder %2 does not exist").arg(path, folder.filePath()));
            if (!folder.isWritable())
                fail(tr("%1: the folder %2 is not writable").arg(path, folder.filePath()));
        }
        // A first save (or one that replaces a file) goes to a temporary file renamed into
        // place once committed, so the target never exists half-written and what was there
        // stays until then; later saves are transactions in the file. The temporary name is
        // unique, so two processes saving beside each other never touch each other's file, and
        // it names the machine and process that write it: one left by a save that was killed
        // (a whole project's size) is removed by the next save of that file on this machine once
        // its process is gone.
        const QString host =
            QSysInfo::machineHostName().isEmpty() ? QStringLiteral("host") : QSysInfo::machineHostName();
        removeAbandonedSaves(dest, host);
        auto uniqueName = [&host](const QString& base) {
            QString name;
            do
                name = base + QStringLiteral(".saving-") + host + QLatin1Char('-') +
                       QString::number(QCoreApplication::applicationPid()) + QLatin1Char('-') +
                       QUuid::createUuid().toString(QUuid::Id128).left(12);
            while (QFileInfo::exists(name) || QFileInfo::exists(name + QStringLiteral("-journal")));
            return name;
        };
        const QString target = existing ? path : uniqueName(dest);
        struct TempGuard
        {
            QString file;
            bool keep = false;
            ~TempGuard()
            {
                if (!keep && !file.isEmpty()) {
                    QFile::remove(file);
                    QFile::remove(file + QStringLiteral("-journal"));
                }
            }
        } guard{existing ? QString() : target};
        // The serial this save writes; the document learns it from the result.
        const QString serial = QUuid::createUuid().toString(QUuid::WithoutBraces);
        r.serial = serial;
        {
            Db db(target, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, Activity::Save, path);
            db.exec("PRAGMA journal_mode = DELETE; PRAGMA synchronous = FULL;");
            if (!existing || db.pragmaInt("PRAGMA user_version") == 0) {
                db.exec("PRAGMA page_size = 32768;");
                db.exec("BEGIN IMMEDIATE");
                db.exec(kSchemaCurrent);
                db.exec(QStringLiteral("PRAGMA application_id = %1; PRAGMA user_version = %2;")
                            .arg(kApplicationId)
                            .arg(kSchemaVersion)
                            .toUtf8()
                            .constData());
            } else {
                const std::int64_t v = db.pragmaInt("PRAGMA user_version");
                if (v > kSchemaVersion)
                    fail(tr("%1: written by a newer Underglass (schema %2); this version reads schemas %3 to "
                            "%4")
                             .arg(path)
                             .arg(v)
                             .arg(kOldestSchema)
                             .arg(kSchemaVersion));
                db.exec("BEGIN IMMEDIATE");
                // Under the write lock, so no other save can come between this check and ours.
                // Only a save into the file the document came from is checked: the serial it knows
                // is that file's.
                if (!doc.serialPath.isEmpty() && sameFile(path, doc.serialPath)) {
                    const QString onDisk = fileSerial(db);
                    if (!onDisk.isEmpty() && onDisk != doc.serial) {
                        sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
                        fail(tr("%1: changed by another program since it was opened or last saved here; "
                                "save under another name (Save As) to keep both")
                                 .arg(path));
                    }
                }
                if (v < kSchemaVersion)
                    migrate(db, v);
            }
            try {
                Saver saver(db, doc, progress, r);
                saver.run();
                // The last moment to cancel: nothing is committed yet.
                if (progress && !progress(r.planesWritten, r.planesWritten))
                    throw Cancelled{};
                db.exec("COMMIT");
            } catch (...) {
                sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
                throw;
            }
        }
        if (!existing) {
            // The new file keeps the access rights of the one it replaces (a read-only file
            // stays read-only).
            if (replacing) {
                struct stat old;
                if (::stat(QFile::encodeName(dest).constData(), &old) == 0)
                    ::chmod(QFile::encodeName(target).constData(), old.st_mode & 07777);
            }
            // A journal left beside the destination (of the file being replaced, or of one
            // removed since) belongs to other contents: SQLite would roll it back into the new
            // file. It is moved aside, not deleted, until the new file is in place: a failed
            // rename puts it back, so the old file keeps what it needs to recover.
            const QString journal = dest + QStringLiteral("-journal");
            QString journalAside;
            if (QFileInfo::exists(journal)) {
                journalAside = uniqueName(journal);
                if (std::rename(QFile::encodeName(journal).constData(),
                                QFile::encodeName(journalAside).constData()) != 0)
                    fail(tr("%1: cannot move the journal %2 aside: %3")
                             .arg(path, journal, QString::fromLocal8Bit(std::strerror(errno))));
            }
            if (std::rename(QFile::encodeName(target).constData(), QFile::encodeName(dest).constData()) !=
                0) {
                const QString why = QString::fromLocal8Bit(std::strerror(errno));
                if (!journalAside.isEmpty())
                    std::rename(QFile::encodeName(journalAside).constData(),
                                QFile::encodeName(journal).constData());
                fail(tr("%1: cannot create: %2").arg(path, why));
            }
            guard.keep = true;
            if (!journalAside.isEmpty())
                QFile::remove(journalAside);
            // The rename is durable only once the folder's entry is on disk: a power cut
            // before that could bring back the old file, or none, after "Saved". (A file
            // system that cannot sync a folder says EINVAL: it has nothing more to do.)
            const QByteArray folder = QFile::encodeName(QFileInfo(dest).absolutePath());
            const int dir = ::open(folder.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (dir < 0 || (::fsync(dir) != 0 && errno != EINVAL && errno != ENOTSUP)) {
                const QString why = QString::fromLocal8Bit(std::strerror(errno));
                if (dir >= 0)
                    ::close(dir);
                fail(tr("%1: saved, but its folder could not be synchronised to disk: %2").arg(path, why));
            }
            ::close(dir);
        }
    });
}

ProjectStore::Result ProjectStore::load(const QString& path, std::unique_ptr<Project>& out, const Progress& progress)
{
    return guarded(path, [&](Result&) {
        DocumentSnapshot doc = openAndRead(path, progress);
        auto project = std::make_unique<Project>();
        project->resetDocument(std::move(doc.settings), std::move(doc.scenes), doc.nextId);
        project->setFilePath(QFileInfo(path).absoluteFilePath());
        project->setSaveSerial(doc.serial);
        out = std::move(project);
    });
}

ProjectStore::Result ProjectStore::validate(const QString& path)
{
    return guarded(path, [&](Result&) {
        const DocumentSnapshot doc = openAndRead(path, {});
        // The recorded input a re-simulation replays (export --resimulate, the render farm):
        // damage there is found now, not frames into a job.
        for (const Scene& sc : doc.scenes)
            for (const Shot& sh : sc.shots)
                for (std::size_t i = 0; i < sh.frames.size(); ++i) {
                    const QByteArray& input = sh.frames[i].recordedInput;
                    if (input.isEmpty())
                        continue;
                    input::SessionHeader header;
                    QList<input::SessionEvent> events;
                    QString why;
                    if (!input::SessionReader::readAll(input, tr("recorded input"), &header, &events, &why,
                                                       input::SessionReader::OpenAtEnd::Allow))
                        fail(tr("%1: shot '%2', frame %3: %4").arg(path, sh.name).arg(i + 1).arg(why));
                }
    });
}

} // namespace ug::core
