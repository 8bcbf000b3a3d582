// scad::run: parse, report reassignments, evaluate on a large-stack thread.
#include "interpreter/interpreter.h"

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "evaluator.h"
#include "log.h"

namespace scad {

const Param* Node::param(const std::string& key) const {
  for (const auto& p : params)
    if (p.first == key) return &p.second;
  return nullptr;
}

namespace {

// openscad prints a non-ECHO message at most five times in a row when it repeats exactly
// (ECHO lines in between do not break the run).
class RepeatFilter {
 public:
  explicit RepeatFilter(MessageSink sink) : sink_(std::move(sink)) {}
  void operator()(Severity s, const std::string& line) {
    if (s != Severity::Echo) {
      if (line == last_) {
        if (++repeats_ > 5) return;
      } else {
        last_ = line;
        repeats_ = 1;
      }
    }
    sink_(s, line);
  }

 private:
  MessageSink sink_;
  std::string last_;
  int repeats_ = 0;
};

struct Reassignment {
  const ast::Assignment* first;
  const ast::Assignment* second;
};

bool sameFile(const ast::Location& a, const ast::Location& b) {
  if (!a.file || !b.file) return !a.file && !b.file;
  return a.file == b.file || *a.file == *b.file;
}

bool before(const ast::Location& a, const ast::Location& b) {
  if (a.firstLine != b.firstLine) return a.firstLine < b.firstLine;
  return a.firstColumn < b.firstColumn;
}

// Collects, for every scope of the file (in source order), each assignment that overwrites
// an earlier one of the same name in the same scope.
void collectReassignments(const ast::Scope& scope, std::vector<Reassignment>& out,
                          const std::function<bool(const ast::Assignment&)>& fromCommandLine) {
  std::map<std::string, const ast::Assignment*> last;
  for (const ast::Assignment& a : scope.assignments) {
    auto it = last.find(a.name);
    if (it != last.end()) {
      if (!fromCommandLine(a)) out.push_back(Reassignment{it->second, &a});
      it->second = &a;
    } else {
      last.emplace(a.name, &a);
    }
  }
  for (const auto& m : scope.modules)
    if (m->body) collectReassignments(*m->body, out, fromCommandLine);
  std::function<void(const ast::ModuleInstantiation&)> walk =
      [&](const ast::ModuleInstantiation& inst) {
        if (inst.scope) collectReassignments(*inst.scope, out, fromCommandLine);
        if (inst.elseScope) collectReassignments(*inst.elseScope, out, fromCommandLine);
      };
  for (const auto& child : scope.children) walk(*child);
}

// Reassignment warnings, with the rules openscad 2021.01's parser applies (observed):
// both in the main program file: "x was assigned on line N but was overwritten"; both in
// one other file (a used library, or an included file on different lines): the same with
// ` of "FILE"` after the line; main file overwritten by an included file: ` of "MAIN"`; an
// included file's assignment overwritten by the main file, and -D assignments: silent.
void reportReassignments(const ast::File& file, Log& log, const std::string& mainFile,
                         int commandLineFromLine) {
  std::vector<Reassignment> list;
  const std::string mainName = log.displayName(mainFile);
  auto nameOf = [&](const ast::Location& l) {
    return l.file ? log.displayName(*l.file) : std::string();
  };
  auto fromCommandLine = [&](const ast::Assignment& a) {
    return commandLineFromLine > 0 && a.loc.firstLine >= commandLineFromLine &&
           nameOf(a.loc) == mainName;
  };
  collectReassignments(file.scope, list, fromCommandLine);
  // Parse order: by position when everything is in one file (includes keep walk order).
  bool oneFile = true;
  for (const auto& r : list)
    if (!sameFile(r.second->loc, list.front().second->loc)) oneFile = false;
  if (oneFile)
    std::stable_sort(list.begin(), list.end(), [](const Reassignment& a, const Reassignment& b) {
      return before(a.second->loc, b.second->loc);
    });
  for (const auto& r : list) {
    const std::string prev = nameOf(r.first->loc), curr = nameOf(r.second->loc);
    std::string text =
        r.second->name + " was assigned on line " + std::to_string(r.first->loc.firstLine);
    if (prev == mainName && curr == mainName) {
      // plain form
    } else if (prev == curr) {
      if (r.first->loc.firstLine == r.second->loc.firstLine) continue;
      text += " of \"" + prev + "\"";
    } else if (prev == mainName) {
      text += " of \"" + prev + "\"";
    } else {
      continue;
    }
    text += " but was overwritten";
    log.message(Severity::Warning, text, &r.second->loc);
  }
}

int countNewlines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  return int(std::count(text.begin(), text.end(), '\n'));
}

std::string absoluteDir(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec);
  return p.parent_path().lexically_normal().string();
}

std::string absolutePath(const std::string& path) {
  std::error_code ec;
  return std::filesystem::absolute(std::filesystem::path(path), ec).lexically_normal().string();
}

struct Job {
  const RunOptions* options;
  Log* log;
  RunResult result;
};

struct UsedLibrary {
  std::shared_ptr<ast::File> file;
  ContextPtr context;
};

void evaluateProgram(Job& job) {
  const RunOptions& options = *job.options;
  Log& log = *job.log;
  RunResult& result = job.result;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point parseStart = Clock::now();
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };

  std::vector<std::string> libraryPath = options.libraryPath;
  for (const auto& p : ast::libraryPathFromEnvironment()) libraryPath.push_back(p);

  ast::ParseResult parsed = ast::parseMainFile(options.file, options.defines, libraryPath);
  // Parse-time reassignment warnings come before anything else, parser errors after them.
  int cmdLine = options.defines.empty() ? 0 : countNewlines(options.file) + 3;
  if (parsed.file) reportReassignments(*parsed.file, log, options.file, cmdLine);
  for (const auto& m : parsed.messages) log.message(Severity::Plain, m.text);
  if (!parsed.file) {
    result.exitCode = 1;
    result.parseSeconds = since(parseStart);
    return;
  }
  result.parsed = true;

  // `use`d libraries, parsed once each (transitively), their warnings after the main file's.
  std::map<std::string, std::shared_ptr<ast::File>> libraries;
  std::vector<std::string> order;
  std::function<void(const ast::File&)> loadUses = [&](const ast::File& f) {
    for (const std::string& path : f.uses) {
      if (libraries.count(path)) continue;
      libraries[path] = nullptr;
      ast::ParseResult lib = ast::parseLibraryFile(path, absoluteDir(options.file), libraryPath);
      for (const auto& m : lib.messages) log.message(Severity::Plain, m.text);
      if (!lib.file) continue;
      reportReassignments(*lib.file, log, options.file, 0);
      libraries[path] = lib.file;
      loadUses(*lib.file);
      order.push_back(path);
    }
  };
  loadUses(*parsed.file);
  result.parseSeconds = since(parseStart);
  const Clock::time_point evaluateStart = Clock::now();

  Evaluator ev(log, options.file);
  ev.scanNames(*parsed.file);
  for (const auto& lib : libraries) {
    if (!lib.second) continue;
    ev.scanNames(*lib.second);
    ev.setErrorFileName(log.displayName(absolutePath(lib.first)),
                        std::filesystem::path(lib.first).filename().string());
  }
  ContextPtr root = ev.makeRootContext();
  auto top = std::make_shared<Node>();
  top->name = "group";
  result.root = top;
  try {
    std::map<std::string, ContextPtr> libContexts;
    std::function<ContextPtr(const std::string&)> libContext =
        [&](const std::string& path) -> ContextPtr {
      auto it = libContexts.find(path);
      if (it != libContexts.end()) return it->second;
      libContexts[path] = nullptr;  // cycle guard
      const auto& lib = libraries[path];
      if (!lib) return nullptr;
      std::vector<ConstContextPtr> used;
      for (const auto& u : lib->uses)
        if (ContextPtr c = libContext(u)) used.push_back(c);
      ContextPtr c = ev.makeFileContext(lib->scope, root, nullptr, std::move(used), true);
      libContexts[path] = c;
      return c;
    };
    std::vector<ConstContextPtr> used;
    for (const auto& u : parsed.file->uses)
      if (ContextPtr c = libContext(u)) used.push_back(c);
    ContextPtr fileCtx = ev.makeFileContext(parsed.file->scope, root, nullptr, std::move(used));
    for (const auto& inst : parsed.file->scope.children)
      ev.instantiate(*inst, fileCtx, top->children);
  } catch (const EvalError&) {
    // The ERROR and TRACE lines are printed; openscad exports nothing after a stopped run.
    result.evaluationError = true;
    top->children.clear();
  }
  result.evaluateSeconds = since(evaluateStart);
}

void* threadMain(void* arg) {
  evaluateProgram(*static_cast<Job*>(arg));
  return nullptr;
}

}  // namespace

RunResult run(const RunOptions& options, const MessageSink& sink) {
  RepeatFilter filter(sink);
  Log log([&filter](Severity s, const std::string& line) { filter(s, line); });
  log.setMainDirectory(absoluteDir(options.file));
  Job job{&options, &log, RunResult{}};

  // Evaluate on a thread with a large stack: recursion depth is limited explicitly, and this
  // leaves ample room for deeply nested expressions.
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, size_t(1) << 30);
  pthread_t thread;
  if (pthread_create(&thread, &attr, threadMain, &job) == 0) {
    pthread_join(thread, nullptr);
  } else {
    evaluateProgram(job);
  }
  pthread_attr_destroy(&attr);
  return job.result;
}

}  // namespace scad
