// ot_load_tnz — loads .tnz scenes with OpenToonz's own code (ToonzScene::load: the scene project's
// lookup, loadTnzFile, every level's load; toonzlib, tnzbase, tnzext and tnzcore built from OpenToonz's
// source by scripts/opentoonz-check.sh) and prints its xsheet: the levels (name, path as written, path
// decoded, type, frame ids loaded) and per column its cells, row by row. A manual check, never built by
// CI or CTest.
// Setup as tcomposer's main does it, minimally: a throw-away stuff folder holding the sandbox project
// (a scene outside any project belongs to it), the .pli reader registered (image/tiio.cpp).
// In: STUFF_DIR SCENE.tnz…  Out: one JSON line per scene on stdout; exit 1 when a scene fails to load.
#include "tiio_pli.h"
#include "tlevel_io.h"
#include "tfiletype.h"
#include "tenv.h"
#include "tthread.h"
#include "tsystem.h"
#include "tfilepath.h"
#include "texception.h"
#include "tstream.h"

#include "toonz/toonzscene.h"
#include "toonz/tproject.h"
#include "toonz/levelset.h"
#include "toonz/txsheet.h"
#include "toonz/txshcolumn.h"
#include "toonz/txshcell.h"
#include "toonz/txshlevel.h"
#include "toonz/txshsimplelevel.h"

#include <QCoreApplication>
#include <QDir>

#include <cstdio>
#include <string>

namespace {

std::string quoted(const std::wstring& w)
{
    std::string s = "\"";
    for (wchar_t c : w) {
        if (c == L'"' || c == L'\\') s += '\\';
        s += c < 128 ? static_cast<char>(c) : '?';
    }
    return s + "\"";
}

const char* columnType(TXshColumn::ColumnType t)
{
    switch (t) {
    case TXshColumn::eLevelType: return "level";
    case TXshColumn::eSoundType: return "sound";
    case TXshColumn::eSoundTextType: return "sound_text";
    case TXshColumn::eZeraryFxType: return "zerary_fx";
    case TXshColumn::ePaletteType: return "palette";
    case TXshColumn::eMeshType: return "mesh";
    }
    return "?";
}

std::string describe(ToonzScene& scene)
{
    std::string out = ", \"frame_count\": " + std::to_string(scene.getFrameCount());
    out += ", \"project\": " + quoted(scene.getProject() ? scene.getProject()->getName().getWideString() : L"");
    out += ", \"levels\": [";
    TLevelSet* set = scene.getLevelSet();
    for (int i = 0; i < set->getLevelCount(); ++i) {
        TXshLevel* l = set->getLevel(i);
        out += (i ? ", " : "") + std::string("{\"name\": ") + quoted(l->getName());
        out += ", \"type\": " + std::to_string(l->getType());
        if (TXshSimpleLevel* sl = l->getSimpleLevel()) {
            out += ", \"path\": " + quoted(sl->getPath().getWideString());
            const TFilePath decoded = scene.decodeFilePath(sl->getPath());
            out += ", \"decoded\": " + quoted(decoded.getWideString());
            out += ", \"exists\": " + std::string(TFileStatus(decoded).doesExist() ? "true" : "false");
            out += ", \"frames\": [";
            std::vector<TFrameId> fids;
            sl->getFids(fids);
            for (size_t k = 0; k < fids.size(); ++k) out += (k ? ", \"" : "\"") + fids[k].expand(TFrameId::NO_PAD) + "\"";
            out += "]";
        }
        out += "}";
    }
    out += "], \"columns\": [";
    TXsheet* xsh = scene.getXsheet();
    for (int c = 0; c < xsh->getColumnCount(); ++c) {
        TXshColumn* col = xsh->getColumn(c);
        out += c ? ", " : "";
        if (!col) {
            out += "{\"index\": " + std::to_string(c + 1) + ", \"type\": \"empty\"}";
            continue;
        }
        out += "{\"index\": " + std::to_string(c + 1) + ", \"type\": \"" + columnType(col->getColumnType()) + "\"";
        int r0 = 0, r1 = -1;
        col->getRange(r0, r1);
        out += ", \"rows\": [";  // one per row from 0 to the last exposed: [level name, frame id] or null
        for (int r = 0; r <= r1; ++r) {
            const TXshCell& cell = xsh->getCell(r, c);
            out += r ? ", " : "";
            if (cell.isEmpty()) out += "null";
            else out += "[" + quoted(cell.m_level->getName()) + ", \"" + cell.m_frameId.expand(TFrameId::NO_PAD) + "\"]";
        }
        out += "]}";
    }
    return out + "]";
}

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: ot_load_tnz STUFF_DIR SCENE.tnz...\n");
        return 2;
    }
    QCoreApplication app(argc, argv);  // TFileStatus and the project's QSettings need one
    TThread::init();
    TEnv::setRootVarName("OPENTOONZROOT");
    TEnv::setSystemVarPrefix("OPENTOONZ");
    TEnv::setApplicationFileName(argv[0]);
    TEnv::setStuffDir(TFilePath(argv[1]));  // absolute (TProjectManager asserts it)
    QDir().mkpath(QString(argv[1]) + "/profiles/layouts/rooms/Default");  // Preferences needs a room
    TProjectManager* pm = TProjectManager::instance();
    pm->addProjectsRoot(TFilePath(argv[1]) + "projects");  // as addDefaultProjectsRoot (private)
    pm->createSandboxIfNeeded();
    TLevelWriter::define("pli", TLevelWriterPli::create, false);  // as image/tiio.cpp's initImageIo
    TLevelReader::define("pli", TLevelReaderPli::create);
    TFileType::declare("pli", TFileType::VECTOR_LEVEL);

    int failed = 0;
    for (int a = 2; a < argc; ++a) {
        const std::string path = argv[a];
        std::string out = "{\"file\": \"" + path + "\"";
        try {
            ToonzScene scene;
            scene.load(TFilePath(path));
            out += describe(scene);
        } catch (const TException& e) {
            out += ", \"error\": " + quoted(e.getMessage());
            ++failed;
        } catch (const std::exception& e) {
            out += ", \"error\": \"" + std::string(e.what()) + "\"";
            ++failed;
        } catch (...) {
            out += ", \"error\": \"unknown exception\"";
            ++failed;
        }
        std::printf("%s}\n", out.c_str());
    }
    return failed ? 1 : 0;
}
