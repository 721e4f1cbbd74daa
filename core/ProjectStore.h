#pragma once
// Reads and writes `.ugproj` files: one SQLite database per project.
//
// The document tables are rewritten on every save; canvas planes (one channel of one
// 64x64 tile) are zstd-compressed blobs keyed by a BLAKE2b hash of their content, so a
// plane shared by a hundred frames is stored once and a save writes only planes the file
// does not hold yet. A save is one transaction: a process killed at any moment leaves the
// last committed save whole. Every save writes a new random save serial into the file's meta
// table; a save into the file a document came from refuses when the serial there is no longer
// the one the document knows (another program saved since). Opening validates everything it reads (schema,
// ids, references, sizes, hashes) and reports the first problem in one sentence naming it; no value read from
// a file can make it allocate without bound.
#include "Document.h"

#include <QString>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace ug::core {

class Project;

// Everything a save needs, copied out of a Project on its thread (cheap: canvases share
// their planes), so the save itself may run on a worker thread.
struct DocumentSnapshot
{
    ProjectSettings settings;
    std::vector<Scene> scenes;
    Id nextId = 1;
    // The save serial of the file at serialPath as this document last saw it (loaded from it or
    // saved there; empty: the file had none). An Update-mode save into serialPath refuses to
    // write when the file holds another serial: someone else saved there meanwhile.
    QString serial;
    QString serialPath;
};

class ProjectStore
{
public:
    static constexpr std::uint32_t kApplicationId = 0x55475052; // "UGPR"
    static constexpr int kSchemaVersion = 3;
    static constexpr int kOldestSchema = 1;

    // Progress reports (done, total) in units of planes; returning false cancels.
    using Progress = std::function<bool(std::int64_t done, std::int64_t total)>;

    struct Result
    {
        bool ok = false;
        bool cancelled = false;
        QString error;                 // one sentence, names the file and the problem
        std::int64_t planesWritten = 0; // new planes stored by a save
        std::int64_t planesReused = 0;  // planes the file already held
        std::int64_t rawBytes = 0;      // uncompressed bytes of the planes written
        std::int64_t storedBytes = 0;   // compressed bytes of the planes written
        QString serial;                 // the save serial a successful save wrote into the file
    };

    static DocumentSnapshot snapshot(const Project& project);
    // Update: a save over an existing project is a transaction in that file. Replace: the
    // document is written to a new file that takes the place of whatever is at `path` only once
    // it is complete, so a failed or cancelled save leaves the old file as it was.
    enum class SaveMode { Update, Replace };
    static Result save(const DocumentSnapshot& doc, const QString& path, const Progress& progress = {},
                       SaveMode mode = SaveMode::Update);
    // Saving the project into its own file (or a project without one) also updates its save
    // serial (Project::saveSerial()).
    static Result save(Project& project, const QString& path, const Progress& progress = {},
                       SaveMode mode = SaveMode::Update);

    // On success `out` holds the project (its file path set, undo stack clean).
    static Result load(const QString& path, std::unique_ptr<Project>& out, const Progress& progress = {});
    // Opens and checks a file as load does, without keeping it.
    static Result validate(const QString& path);
};

} // namespace ug::core
