#include <orca/common/Error.h>
#include <orca/constraint/GenericConstraint.h>
#include <orca/controller/Controller.h>
#include <orca/robot/RobotModel.h>
#include <orca/runtime/CycleRecorder.h>
#include <orca/task/GenericTask.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace orca::runtime {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The writer's pause when the buffer is empty: it never wakes the loop, so
/// it only bounds how stale the file is.
constexpr auto kWriterPause = std::chrono::milliseconds(2);
constexpr int kDoubleChars = 26; ///< "-1.2345678901234567e-308,"

const char* const kCycleColumns[] = {"time",          "return_code",    "command_source", "levels",
                                     "qp_variables",  "qp_constraints", "qp_iterations",  "qp_solve_time"};
const char* const kWrenchAxes[] = {"fx", "fy", "fz", "tx", "ty", "tz"};

/// A name as one CSV field: quoted if it holds a comma, a quote or a line break.
std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (const char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

} // namespace

CycleRecorder::CycleRecorder(const optim::Controller& controller, const std::string& path, int capacity)
    : controller_(controller)
    , capacity_(capacity)
{
    if (capacity < 1)
        throw Error("CycleRecorder: the capacity must be at least one cycle, got " + std::to_string(capacity));
    for (const char* column : kCycleColumns)
        columns_.emplace_back(column);
    int widest_task = 0, tallest_task = 0;
    for (const auto& task : controller.getTasks()) {
        tasks_.push_back(task);
        columns_.push_back(csvField("task." + task->getName() + ".weight"));
        columns_.push_back(csvField("task." + task->getName() + ".residual"));
        widest_task = std::max(widest_task, task->getEuclidianNorm().cols());
        tallest_task = std::max(tallest_task, task->getEuclidianNorm().rows());
        if (task->ownsExternalWrench())
            wrench_owners_.push_back(task);
    }
    for (const auto& constraint : controller.getConstraints())
        if (constraint->ownsExternalWrench())
            wrench_owners_.push_back(constraint);
    for (const auto& owner : wrench_owners_)
        for (const char* axis : kWrenchAxes)
            columns_.push_back(csvField("wrench." + owner->getName() + "." + axis));
    for (const auto& joint : controller.getRobotModel()->getJointNames())
        columns_.push_back(csvField("tau." + joint));
    width_ = static_cast<int>(columns_.size());

    buffer_.setZero(width_, capacity_);
    // Room for tasks resized later (a contact added, a wrench more in X).
    const int room = controller.getControlVariableMapping().getTotalSize();
    variable_.setZero(widest_task + room);
    rows_.setZero(tallest_task + room);
    line_.resize(static_cast<std::size_t>(width_) * kDoubleChars + 2);
    stdio_buffer_.resize(1 << 16);

    file_ = std::fopen(path.c_str(), "w");
    if (!file_)
        throw Error("CycleRecorder: cannot open '" + path + "' for writing");
    // stdio's own buffer would be allocated at the first write, by the writer.
    std::setvbuf(file_, stdio_buffer_.data(), _IOFBF, stdio_buffer_.size());
    std::string header;
    for (const auto& column : columns_)
        header += (header.empty() ? "" : ",") + column;
    header += "\n";
    std::fputs(header.c_str(), file_);
    writer_ = std::thread([this] { write(); });
}

CycleRecorder::~CycleRecorder() { close(); }

void CycleRecorder::close()
{
    if (closing_.exchange(true))
        return;
    if (writer_.joinable())
        writer_.join();
}

double CycleRecorder::residual(const task::GenericTask& task)
{
    const auto& norm = task.getEuclidianNorm();
    const Eigen::VectorXd& x = controller_.getSolution();
    int n = 0;
    for (const auto& segment : task.getSegments()) {
        if (n + segment.size > variable_.size() || segment.start + segment.size > x.size())
            return kNaN;
        variable_.segment(n, segment.size) = x.segment(segment.start, segment.size);
        n += segment.size;
    }
    const int rows = norm.rows();
    if (n != norm.cols() || rows > rows_.size())
        return kNaN;
    auto r = rows_.head(rows);
    if (norm.isIdentity())
        r = variable_.head(n) + norm.f();
    else
        r.noalias() = norm.E() * variable_.head(n), r += norm.f();
    return std::sqrt(norm.getNormWeights().dot(r.cwiseAbs2()));
}

void CycleRecorder::record(double time)
{
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (closing_.load(std::memory_order_relaxed) ||
        head - tail_.load(std::memory_order_acquire) >= static_cast<std::uint64_t>(capacity_)) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return;
    }
    auto slot = buffer_.col(static_cast<Eigen::Index>(head % static_cast<std::uint64_t>(capacity_)));
    const auto& problem = controller_.getSolvedProblem();
    const auto& solver = controller_.getSolver();
    int k = 0;
    slot[k++] = time;
    slot[k++] = static_cast<double>(controller_.getReturnCode());
    slot[k++] = static_cast<double>(controller_.getCommandSource());
    slot[k++] = controller_.getNumberOfSolvedLevels();
    slot[k++] = problem.getNumberOfVariables();
    slot[k++] = problem.getNumberOfConstraints();
    slot[k++] = solver.getIterations();
    slot[k++] = solver.getSolveTime();
    for (const auto& task : tasks_) {
        slot[k++] = task->getEffectiveWeight();
        slot[k++] = residual(*task);
    }
    const Eigen::VectorXd& x = controller_.getSolution();
    const auto& mapping = controller_.getControlVariableMapping();
    for (const auto& owner : wrench_owners_) {
        const int index = owner->getExternalWrenchIndex();
        const bool present = index >= 0 && index < mapping.getNumberOfExternalWrenches();
        const int start = present ? mapping.getIndex(optim::ControlVariable::ExternalWrench, index) : 0;
        for (int axis = 0; axis < 6; ++axis)
            slot[k++] = present && start + 6 <= x.size() ? x[start + axis] : kNaN;
    }
    const Eigen::VectorXd& tau = controller_.getJointTorqueCommand();
    for (int j = 0; j < width_ - k; ++j)
        slot[k + j] = j < tau.size() ? tau[j] : kNaN;
    head_.store(head + 1, std::memory_order_release);
    recorded_.fetch_add(1, std::memory_order_relaxed);
}

void CycleRecorder::write()
{
    bool unflushed = true;
    for (;;) {
        const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
        if (tail == head_.load(std::memory_order_acquire)) {
            // closing_ is read before head_ is read again: a cycle recorded
            // before close() is always written.
            if (closing_.load(std::memory_order_acquire) && tail == head_.load(std::memory_order_acquire))
                break;
            if (unflushed)
                std::fflush(file_); // the file holds every cycle recorded before the pause
            unflushed = false;
            std::this_thread::sleep_for(kWriterPause);
            continue;
        }
        unflushed = true;
        const auto slot = buffer_.col(static_cast<Eigen::Index>(tail % static_cast<std::uint64_t>(capacity_)));
        char* out = line_.data();
        for (int i = 0; i < width_; ++i)
            out += std::snprintf(out, kDoubleChars, i + 1 < width_ ? "%.17g," : "%.17g\n", slot[i]);
        std::fwrite(line_.data(), 1, static_cast<std::size_t>(out - line_.data()), file_);
        tail_.store(tail + 1, std::memory_order_release);
        written_.fetch_add(1, std::memory_order_relaxed);
    }
    std::fclose(file_);
    file_ = nullptr;
}

} // namespace orca::runtime
