#include "minnaert/engine/JobSystem.h"

#include <algorithm>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/flow_graph.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "minnaert/engine/Access.h"
#include "minnaert/engine/JobGraph.h"
#include "minnaert/engine/Trace.h"

namespace mn {

namespace {
inline void runChunk(Trace* trace, const char* name, std::size_t c, std::size_t n,
                     std::size_t grain, unsigned worker,
                     FunctionRef<void(IndexRange, unsigned)>& body) {
    MN_TRACE_ZONE(trace, name);
    const std::size_t b = c * grain;
    body(IndexRange{b, std::min(n, b + grain)}, worker);
}
}  // namespace

// ---------------------------------------------------------------- serial

void SerialJobSystem::parallelFor(const char* name, std::size_t n, std::size_t grain,
                                  FunctionRef<void(IndexRange, unsigned)> body) {
    if (grain == 0) throw std::invalid_argument("parallelFor: grain must be > 0");
    const std::size_t chunks = chunkCount(n, grain);
    for (std::size_t c = 0; c < chunks; ++c) runChunk(trace_, name, c, n, grain, 0, body);
}

void SerialJobSystem::run(JobGraph& graph) {
    if (!graph.built()) throw std::logic_error("JobSystem::run: graph not built");
    // Declaration order is a topological order (every edge points forward).
    for (std::size_t i = 0; i < graph.size(); ++i) graph.runNode(i);
}

// ---------------------------------------------------------------- TBB

struct TbbJobSystem::Impl {
    unsigned threads;
    tbb::task_arena arena;
    explicit Impl(unsigned t) : threads(t), arena(static_cast<int>(t)) {}
};

namespace {
// The flow graph of one JobGraph, built once and re-run by one try_put.
struct TbbExecutor final : JobGraph::Executor {
    tbb::flow::graph g;
    tbb::flow::broadcast_node<tbb::flow::continue_msg> start{g};
    std::vector<std::unique_ptr<tbb::flow::continue_node<tbb::flow::continue_msg>>> nodes;

    explicit TbbExecutor(JobGraph& jg) {
        using tbb::flow::continue_msg;
        nodes.reserve(jg.size());
        for (std::size_t i = 0; i < jg.size(); ++i)
            nodes.push_back(std::make_unique<tbb::flow::continue_node<continue_msg>>(
                g, [&jg, i](const continue_msg&) { jg.runNode(i); }));
        for (std::size_t i = 0; i < jg.size(); ++i) {
            if (jg.predecessors(i).empty()) tbb::flow::make_edge(start, *nodes[i]);
            for (std::uint32_t p : jg.predecessors(i)) tbb::flow::make_edge(*nodes[p], *nodes[i]);
        }
    }
};
}  // namespace

TbbJobSystem::TbbJobSystem(unsigned threads) {
    if (threads == 0) threads = static_cast<unsigned>(tbb::info::default_concurrency());
    impl_ = std::make_unique<Impl>(threads);
}

TbbJobSystem::~TbbJobSystem() = default;

unsigned TbbJobSystem::threadCount() const { return impl_->threads; }

unsigned TbbJobSystem::currentWorker() const {
    const int i = tbb::this_task_arena::current_thread_index();
    if (i < 0 || static_cast<unsigned>(i) >= impl_->threads) return 0;
    return static_cast<unsigned>(i);
}

void TbbJobSystem::parallelFor(const char* name, std::size_t n, std::size_t grain,
                               FunctionRef<void(IndexRange, unsigned)> body) {
    if (grain == 0) throw std::invalid_argument("parallelFor: grain must be > 0");
    const std::size_t chunks = chunkCount(n, grain);
    if (chunks == 0) return;
    if (chunks == 1) {  // no task overhead for a single chunk
        runChunk(trace_, name, 0, n, grain, currentWorker(), body);
        return;
    }
    const SystemDesc* system = access::current();  // the chunks run on behalf of the caller's system
    impl_->arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, chunks, 1),
            [&](const tbb::blocked_range<std::size_t>& r) {
                const access::Scope running(system);
                const unsigned worker = currentWorker();
                for (std::size_t c = r.begin(); c != r.end(); ++c)
                    runChunk(trace_, name, c, n, grain, worker, body);
            },
            tbb::simple_partitioner());
    });
}

void TbbJobSystem::run(JobGraph& graph) {
    if (!graph.built()) throw std::logic_error("JobSystem::run: graph not built");
    auto& exec = graph.executor();
    impl_->arena.execute([&] {
        // A flow graph runs its nodes in the arena it was made in: made outside this
        // arena, the nodes ran in the process's default arena, and the parallelFor
        // inside a node could not share its chunks with this arena's other thread
        // (one thread did nearly all the work of a step).
        if (!exec) exec = std::make_unique<TbbExecutor>(graph);
        auto* e = static_cast<TbbExecutor*>(exec.get());
        e->start.try_put(tbb::flow::continue_msg());
        e->g.wait_for_all();
    });
}

std::unique_ptr<JobSystem> makeJobSystem(unsigned threads) {
    if (threads == 1) return std::make_unique<SerialJobSystem>();
    return std::make_unique<TbbJobSystem>(threads);
}

}  // namespace mn
