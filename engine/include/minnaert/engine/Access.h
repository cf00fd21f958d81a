#pragma once
// Declared-access checking: while a job-graph system runs, every column it
// touches through Storage must be among its declared reads or writes.
//
// JobGraph::runNode makes the running system current on its thread (and the
// job system carries it into the chunks of a parallelFor). With checking on:
//   - taking a column's data (Column<T>::data(), operator[], span()) needs the
//     column's resource "<table>.<column>" and the table's resource "<table>"
//     in the system's reads or writes; a system that writes "<table>" (adds,
//     removes or reorders its rows) may touch all of its columns;
//   - a structural change of a table (add, remove, clear, reserve, permute, a
//     new column) needs "<table>" in the system's writes.
// A violation throws AccessError naming the system and the resource. Outside
// any system (host code between steps) nothing is checked. Reads and writes
// of a column are not told apart (a column's data is a mutable pointer), and
// resources that are not tables (a grid a module owns) are not seen.
//
// Checking is a run-time switch: on by default in builds without NDEBUG, and
// where the environment sets MN_CHECK_ACCESS=1; the test executables turn it
// on. Off, a column access costs one predictable branch.
#include <stdexcept>
#include <string>

namespace mn {

struct SystemDesc;

class AccessError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

namespace access {

namespace detail {
extern bool gChecking;
}

inline bool checking() { return detail::gChecking; }
void setChecking(bool on);

// The system running on this thread (null outside the job graph).
const SystemDesc* current();

// Makes `system` current on this thread for the scope's lifetime (restores the
// previous one after, so nested runs on a waiting worker thread stay right).
class Scope {
public:
    explicit Scope(const SystemDesc* system);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

private:
    const SystemDesc* previous_;
};

// Throws AccessError unless the current system (if any) may touch the column
// `columnResource` of the table `table`.
void checkColumn(const std::string& table, const std::string& columnResource);
// Throws AccessError unless the current system (if any) writes `table`.
void checkStructure(const std::string& table, const char* what);

}  // namespace access
}  // namespace mn
