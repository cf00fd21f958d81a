#include "minnaert/engine/Access.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "minnaert/engine/JobGraph.h"

namespace mn::access {

namespace {
bool initialChecking() {
    if (const char* e = std::getenv("MN_CHECK_ACCESS")) return std::strcmp(e, "0") != 0;
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}
thread_local const SystemDesc* tCurrent = nullptr;

bool declares(const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}
}  // namespace

namespace detail {
bool gChecking = initialChecking();
}

void setChecking(bool on) { detail::gChecking = on; }

const SystemDesc* current() { return tCurrent; }

Scope::Scope(const SystemDesc* system) : previous_(tCurrent) { tCurrent = system; }
Scope::~Scope() { tCurrent = previous_; }

void checkColumn(const std::string& table, const std::string& columnResource) {
    const SystemDesc* s = tCurrent;
    if (!s) return;
    if (declares(s->writes, table)) return;  // rows added, removed or reordered: every column
    const bool column = declares(s->reads, columnResource) || declares(s->writes, columnResource);
    const bool rows = declares(s->reads, table);
    if (column && rows) return;
    std::string m = "system '" + s->name + "' touched column '" + columnResource + "'";
    if (!column) m += " without declaring it in its reads or writes";
    if (!column && !rows) m += ", nor";
    else if (!rows) m += " without declaring";
    if (!rows) m += " its table '" + table + "'";
    throw AccessError(m);
}

void checkStructure(const std::string& table, const char* what) {
    const SystemDesc* s = tCurrent;
    if (!s || declares(s->writes, table)) return;
    throw AccessError("system '" + s->name + "' changed the rows of table '" + table + "' (" + what +
                      ") without declaring '" + table + "' in its writes");
}

}  // namespace mn::access
