#include "minnaert/engine/JobGraph.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>
#include <unordered_map>

#include "minnaert/engine/Access.h"
#include "minnaert/engine/Module.h"

namespace mn {

void JobGraph::declareResource(const std::string& name) {
    if (!hasResource(name)) resources_.push_back(name);
}

bool JobGraph::hasResource(const std::string& name) const {
    return std::find(resources_.begin(), resources_.end(), name) != resources_.end();
}

void JobGraph::add(SystemDesc system) {
    if (built_) throw JobGraphError("job graph: cannot add system '" + system.name + "' after build()");
    systems_.push_back(std::move(system));
}

void JobGraph::extend(const std::string& system, const std::vector<std::string>& reads,
                      const std::vector<std::string>& writes) {
    if (built_) throw JobGraphError("job graph: cannot extend system '" + system + "' after build()");
    const std::int64_t i = indexOf(system);
    if (i < 0) throw JobGraphError("job graph: cannot extend system '" + system + "': no system of that name");
    extendAccess(systems_[static_cast<std::size_t>(i)], reads, writes);
}

void extendAccess(SystemDesc& system, const std::vector<std::string>& reads, const std::vector<std::string>& writes) {
    auto has = [](const std::vector<std::string>& v, const std::string& r) {
        return std::find(v.begin(), v.end(), r) != v.end();
    };
    for (const std::string& w : writes) {
        std::erase(system.reads, w);  // a read-write resource goes in writes only
        if (!has(system.writes, w)) system.writes.push_back(w);
    }
    for (const std::string& r : reads)
        if (!has(system.reads, r) && !has(system.writes, r)) system.reads.push_back(r);
}

std::int64_t JobGraph::indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < systems_.size(); ++i)
        if (systems_[i].name == name) return static_cast<std::int64_t>(i);
    return -1;
}

void JobGraph::build() {
    std::ostringstream errors;
    std::unordered_map<std::string, std::size_t> names;
    for (std::size_t i = 0; i < systems_.size(); ++i) {
        const SystemDesc& s = systems_[i];
        if (s.name.empty()) errors << "system #" << i << " has no name\n";
        if (auto [it, fresh] = names.emplace(s.name, i); !fresh)
            errors << "systems #" << it->second << " and #" << i << " are both named '" << s.name << "'\n";
        if (!s.run) errors << "system '" << s.name << "' has nothing to run\n";
        if (s.reads.empty() && s.writes.empty())
            errors << "system '" << s.name << "' declares no reads and no writes\n";
        std::set<std::string> seen;
        for (const auto* list : {&s.reads, &s.writes})
            for (const std::string& r : *list) {
                if (!hasResource(r))
                    errors << "system '" << s.name << "' uses undeclared resource '" << r << "'\n";
                if (!seen.insert(r).second)
                    errors << "system '" << s.name << "' names resource '" << r
                           << "' more than once (a read-write resource goes in writes only)\n";
            }
    }
    if (const std::string e = errors.str(); !e.empty())
        throw JobGraphError("job graph: invalid declarations:\n" + e);

    edges_.clear();
    preds_.assign(systems_.size(), {});
    succs_.assign(systems_.size(), {});
    struct Access {
        std::int64_t lastWriter = -1;
        std::vector<std::uint32_t> readersSinceWrite;
    };
    std::unordered_map<std::string, Access> access;
    auto addEdge = [&](std::uint32_t from, std::uint32_t to, const std::string& res) {
        if (from == to) return;
        edges_.push_back(Edge{from, to, res});
        if (std::find(preds_[to].begin(), preds_[to].end(), from) == preds_[to].end()) {
            preds_[to].push_back(from);
            succs_[from].push_back(to);
        }
    };
    for (std::uint32_t i = 0; i < systems_.size(); ++i) {
        const SystemDesc& s = systems_[i];
        for (const std::string& r : s.reads) {  // depends on: the last writer of r
            Access& a = access[r];
            if (a.lastWriter >= 0) addEdge(static_cast<std::uint32_t>(a.lastWriter), i, r);
        }
        for (const std::string& r : s.writes) {  // depends on: last writer and readers since
            Access& a = access[r];
            if (a.lastWriter >= 0) addEdge(static_cast<std::uint32_t>(a.lastWriter), i, r);
            for (std::uint32_t rd : a.readersSinceWrite) addEdge(rd, i, r);
        }
        for (const std::string& r : s.reads) access[r].readersSinceWrite.push_back(i);
        for (const std::string& r : s.writes) {
            access[r].lastWriter = i;
            access[r].readersSinceWrite.clear();
        }
    }
    timingSlots_.assign(systems_.size(), 0);
    if (ctx_)
        for (std::size_t i = 0; i < systems_.size(); ++i)
            timingSlots_[i] = ctx_->timings.add(systems_[i].name);
    executor_.reset();
    built_ = true;
}

bool JobGraph::hasEdge(const std::string& from, const std::string& to) const {
    const std::int64_t f = indexOf(from), t = indexOf(to);
    if (f < 0 || t < 0) return false;
    const auto& p = preds_[static_cast<std::size_t>(t)];
    return std::find(p.begin(), p.end(), static_cast<std::uint32_t>(f)) != p.end();
}

void JobGraph::runNode(std::size_t i) {
    if (!ctx_) throw JobGraphError("job graph: no context set before running '" + systems_[i].name + "'");
    const auto t0 = std::chrono::steady_clock::now();
    {
        MN_TRACE_ZONE(ctx_->trace, systems_[i].name.c_str());
        const access::Scope running(&systems_[i]);  // declared access is checked against it
        systems_[i].run(*ctx_);
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ctx_->timings.record(timingSlots_[i], ms);
}

namespace {
std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? "-" : s;
}
}  // namespace

std::string JobGraph::toText() const {
    std::ostringstream o;
    for (std::size_t i = 0; i < systems_.size(); ++i) {
        const SystemDesc& s = systems_[i];
        o << s.name << "\n  reads:  " << joined(s.reads) << "\n  writes: " << joined(s.writes) << "\n";
        for (const Edge& e : edges_)
            if (e.to == i)
                o << "  depends on: " << systems_[e.from].name << " (" << e.resource << ")\n";
    }
    return o.str();
}

std::string JobGraph::toDot() const {
    std::ostringstream o;
    o << "digraph steps {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
    for (std::size_t i = 0; i < systems_.size(); ++i)
        o << "  n" << i << " [label=\"" << systems_[i].name << "\"];\n";
    // One arrow per dependent pair, labelled with every resource behind it.
    for (std::size_t to = 0; to < systems_.size(); ++to)
        for (std::uint32_t from : preds_[to]) {
            std::string label;
            for (const Edge& e : edges_)
                if (e.from == from && e.to == to) label += (label.empty() ? "" : "\\n") + e.resource;
            o << "  n" << from << " -> n" << to << " [label=\"" << label << "\"];\n";
        }
    o << "}\n";
    return o.str();
}

}  // namespace mn
