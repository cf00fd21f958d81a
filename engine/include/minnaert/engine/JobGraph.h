#pragma once
// The job graph: systems declare the resources (component columns or other
// named resources) they read and write; the edges follow from the declarations.
//
// Rule, in declaration order: a system that writes R runs after the previous
// writer of R and after every reader of R since that writer; a system that
// reads R runs after the previous writer of R. Readers of the same resource
// have no edge between them and run concurrently. Every edge goes from an
// earlier to a later system, so declaration order is a valid serial order and
// the graph can have no cycle.
//
// Declared access is checked while the graph runs (Access.h): a system that
// touches a column it did not declare throws AccessError naming it.
//
// build() checks the declarations once (unknown resource, duplicate system
// name, a resource named twice by one system, a system that declares nothing)
// and throws JobGraphError naming the systems involved. run() (through a
// JobSystem) re-runs the built graph with no allocation by this code per run.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace mn {

struct SystemContext;

class JobGraphError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct SystemDesc {
    std::string name;                 // unique; also the trace zone name
    std::vector<std::string> reads;   // resources read
    std::vector<std::string> writes;  // resources written (read-write included)
    std::function<void(SystemContext&)> run;
};

// Adds reads and writes to a declaration (a resource both read and written ends in
// writes only; names already there are not repeated).
void extendAccess(SystemDesc& system, const std::vector<std::string>& reads,
                  const std::vector<std::string>& writes);

class JobGraph {
public:
    struct Edge {
        std::uint32_t from;
        std::uint32_t to;
        std::string resource;  // what the edge is for ("depends on:")
    };

    // Resources that exist: columns and named resources registered by modules.
    void declareResource(const std::string& name);
    bool hasResource(const std::string& name) const;

    void add(SystemDesc system);
    // Adds to a system's declared access before build(), for code another module plugs
    // into it (e.g. forces run by sph.forces); throws for an unknown system.
    void extend(const std::string& system, const std::vector<std::string>& reads,
                const std::vector<std::string>& writes);
    // Derives the edges; throws JobGraphError on bad declarations.
    void build();
    bool built() const { return built_; }

    std::size_t size() const { return systems_.size(); }
    const SystemDesc& system(std::size_t i) const { return systems_[i]; }
    const std::vector<Edge>& edges() const { return edges_; }
    // Direct predecessors / successors of node i (deduplicated).
    const std::vector<std::uint32_t>& predecessors(std::size_t i) const { return preds_[i]; }
    const std::vector<std::uint32_t>& successors(std::size_t i) const { return succs_[i]; }
    bool hasEdge(const std::string& from, const std::string& to) const;
    std::int64_t indexOf(const std::string& name) const;

    std::string toText() const;  // one line per system with its reads, writes, deps
    std::string toDot() const;   // Graphviz

    // Context handed to each system when the graph runs (set by the engine,
    // before build() so that each system gets a StepTimings slot).
    void setContext(SystemContext* ctx) { ctx_ = ctx; }
    // Runs node i (with its trace zone and timing). Called by job systems.
    void runNode(std::size_t i);

    // Opaque per-job-system executor cache (e.g. a TBB flow graph), built once.
    struct Executor {
        virtual ~Executor() = default;
    };
    std::unique_ptr<Executor>& executor() { return executor_; }

private:
    std::vector<std::string> resources_;
    std::vector<SystemDesc> systems_;
    std::vector<Edge> edges_;
    std::vector<std::vector<std::uint32_t>> preds_, succs_;
    bool built_ = false;
    SystemContext* ctx_ = nullptr;
    std::vector<std::size_t> timingSlots_;  // StepTimings slot per system
    std::unique_ptr<Executor> executor_;
};

}  // namespace mn
