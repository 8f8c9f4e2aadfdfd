#include "sweeps/run/finished_run.hpp"

#include "engine/simulation.hpp"
#include "output/chunk_pack.hpp"
#include "sweeps/run/early_stop.hpp"
#include "sweeps/studies/model_chaos.hpp"
#include "sweeps/file/label_sweep.hpp"
#include "sweeps/file/run_to_h5.hpp"

#include <algorithm>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>

namespace snake {

namespace {

/// The values as the file keeps them (float32 datasets), so that the worker's label is the one
/// `classify` reads back from the file.
std::vector<double> as_stored(const std::vector<double>& v) {
    std::vector<double> r(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) r[i] = static_cast<double>(static_cast<float>(v[i]));
    return r;
}

/// A residual run (robot_labels.hpp) by its motion alone, from its arrays as the file keeps them.
bool residual_run(const RunRecord& rec) {
    if (rec.t.size() < 2) return false;
    const cls::RobotEvidence ev =
        robot_evidence(rec.t, as_stored(rec.omega), static_cast<std::size_t>(rec.wheels), as_stored(rec.joint_yaw),
                       static_cast<std::size_t>(rec.joints), rec.stats.from, cls::RobotThresholds{}, true);
    return cls::residual(ev.label);
}

FinishedRun simulate_run_unguarded(const SweepConfig& c, std::size_t id) {
    const SimSpec spec = c.run_spec(id);
    RunRecord rec;
    std::unique_ptr<SimulationState> end;  // where a residual run's model tests start
    try {
        Simulation sim(spec);
        rec = sim.run(early_stop_control(spec));
        if (c.model_tests == ModelTests::residual && rec.status == RunStatus::ok)
            end = std::make_unique<SimulationState>(sim.save_state());
    } catch (const std::bad_alloc&) {
        rec = RunRecord{};
        rec.status = RunStatus::error;
        rec.message = kOutOfMemoryMessage;
    } catch (const std::exception& e) {
        rec = RunRecord{};
        rec.status = RunStatus::error;
        rec.message = e.what();
    }
    const auto sid = static_cast<std::int64_t>(id);
    FinishedRun run{sid, to_run_data(sid, spec, rec, &c.record), to_summary_row(sid, spec, rec), rec.status != RunStatus::ok};
    const bool model = rec.status == RunStatus::ok &&
                       (c.model_tests == ModelTests::all || (c.model_tests == ModelTests::residual && end && residual_run(rec)));
    if (model) {
        try {
            add_model_chaos(c.model_tests == ModelTests::all ? model_chaos_tests(spec, c.model_options)
                                                             : model_chaos_tests(spec, residual_options(c, spec), end.get()),
                            run.data);
        } catch (const std::exception& e) {
            run.data.attrs["model_exponent_verdict"] = std::string(to_string(ModelVerdict::undetermined));
            run.data.attrs["model_lyapunov_note"] = std::string("model tests failed: ") + e.what();
        }
    }
    run.data.attrs["run_id"] = sid;  // what --resume checks a group against (sweep_writer.cpp)
    run.data.attrs["config_hash"] = c.hash_hex();
    out::pack_arrays(run.data);  // the deflate here, in parallel, not in the one writer
    return run;
}

}  // namespace

ModelChaosOptions residual_options(const SweepConfig& c, const SimSpec& spec) {
    ModelChaosOptions o = c.model_options;
    const double window = spec.numerics.duration - spec.numerics.transient;
    o.span = std::min(kResidualModelSpan, window > 0 ? window : kResidualModelSpan);
    return o;
}

FinishedRun simulate_run(const SweepConfig& c, std::size_t id) {
    try {
        return simulate_run_unguarded(c, id);
    } catch (const std::bad_alloc&) {  // anywhere: the record, its arrays, the packing
        const SimSpec spec = c.run_spec(id);
        RunRecord rec;
        rec.status = RunStatus::error;
        rec.message = kOutOfMemoryMessage;
        const auto sid = static_cast<std::int64_t>(id);
        FinishedRun run{sid, to_run_data(sid, spec, rec, &c.record), to_summary_row(sid, spec, rec), true};
        run.data.attrs["run_id"] = sid;
        run.data.attrs["config_hash"] = c.hash_hex();
        return run;
    }
}

namespace {

class Writer {
public:
    template <class T>
    void pod(const T& v) {
        const char* p = reinterpret_cast<const char*>(&v);
        buf.insert(buf.end(), p, p + sizeof v);
    }
    void str(const std::string& s) {
        pod<std::uint64_t>(s.size());
        buf.insert(buf.end(), s.begin(), s.end());
    }
    void value(const out::AttrValue& v) {
        pod<std::uint8_t>(static_cast<std::uint8_t>(v.index()));
        if (v.index() == 0) pod(std::get<double>(v));
        else if (v.index() == 1) pod(std::get<std::int64_t>(v));
        else str(std::get<std::string>(v));
    }
    std::vector<char> buf;
};

class Reader {
public:
    explicit Reader(const std::vector<char>& b) : b_(b) {}
    template <class T>
    T pod() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, b_.data() + pos_, sizeof v);
        pos_ += sizeof v;
        return v;
    }
    std::string str() {
        const auto n = pod<std::uint64_t>();
        need(n);
        std::string s(b_.data() + pos_, n);
        pos_ += n;
        return s;
    }
    std::vector<unsigned char> bytes(std::size_t n) {
        need(n);
        std::vector<unsigned char> v(b_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                     b_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
        pos_ += n;
        return v;
    }
    out::AttrValue value() {
        switch (pod<std::uint8_t>()) {
            case 0: return pod<double>();
            case 1: return pod<std::int64_t>();
            case 2: return str();
            default: throw std::runtime_error("malformed run message: bad value tag");
        }
    }
    bool at_end() const { return pos_ == b_.size(); }

private:
    void need(std::size_t n) const {
        if (pos_ + n > b_.size()) throw std::runtime_error("malformed run message: truncated");
    }
    const std::vector<char>& b_;
    std::size_t pos_ = 0;
};

}  // namespace

std::vector<char> serialize(const FinishedRun& r) {
    Writer w;
    w.pod(r.id);
    w.pod<std::uint8_t>(r.failed);
    w.str(r.data.id);
    w.pod<std::uint64_t>(r.data.arrays.size());
    for (const out::Array& a : r.data.arrays) {
        w.str(a.name);
        w.pod<std::uint64_t>(a.rows);
        w.pod<std::uint64_t>(a.cols);
        w.pod<std::uint8_t>(a.float32);
        w.str(a.units);
        w.str(a.description);
        w.pod<std::uint64_t>(a.column_names.size());
        for (const auto& c : a.column_names) w.str(c);
        w.pod<std::uint64_t>(a.data.size());
        const char* p = reinterpret_cast<const char*>(a.data.data());
        w.buf.insert(w.buf.end(), p, p + a.data.size() * sizeof(double));
        w.pod<std::uint64_t>(a.packed.size());
        for (const auto& chunk : a.packed) {
            w.pod<std::uint64_t>(chunk.size());
            w.buf.insert(w.buf.end(), chunk.begin(), chunk.end());
        }
    }
    w.pod<std::uint64_t>(r.data.attrs.size());
    for (const auto& [k, v] : r.data.attrs) {
        w.str(k);
        w.value(v);
    }
    w.pod<std::uint64_t>(r.row.size());
    for (const auto& v : r.row) w.value(v);
    return std::move(w.buf);
}

FinishedRun deserialize(const std::vector<char>& bytes) {
    Reader rd(bytes);
    FinishedRun r;
    r.id = rd.pod<std::int64_t>();
    r.failed = rd.pod<std::uint8_t>() != 0;
    r.data.id = rd.str();
    const auto na = rd.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < na; ++i) {
        out::Array a;
        a.name = rd.str();
        a.rows = rd.pod<std::uint64_t>();
        a.cols = rd.pod<std::uint64_t>();
        a.float32 = rd.pod<std::uint8_t>() != 0;
        a.units = rd.str();
        a.description = rd.str();
        const auto nc = rd.pod<std::uint64_t>();
        for (std::uint64_t c = 0; c < nc; ++c) a.column_names.push_back(rd.str());
        const auto nd = rd.pod<std::uint64_t>();
        a.data.resize(nd);
        for (std::uint64_t d = 0; d < nd; ++d) a.data[d] = rd.pod<double>();
        const auto np = rd.pod<std::uint64_t>();
        for (std::uint64_t c = 0; c < np; ++c) a.packed.push_back(rd.bytes(rd.pod<std::uint64_t>()));
        r.data.arrays.push_back(std::move(a));
    }
    const auto nattr = rd.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < nattr; ++i) {
        std::string k = rd.str();
        r.data.attrs[k] = rd.value();
    }
    const auto nrow = rd.pod<std::uint64_t>();
    for (std::uint64_t i = 0; i < nrow; ++i) r.row.push_back(rd.value());
    if (!rd.at_end()) throw std::runtime_error("malformed run message: trailing bytes");
    return r;
}

}  // namespace snake
