#include "apps/ResultsFolder.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

const char *const terraplan::apps::RESULTS_MARKER = ".terraplan-bench";

namespace
{
    using Marker = terraplan::apps::ResultsMarker;

    Marker readMarker(const fs::path &folder)
    {
        Marker m;
        std::ifstream in(folder / terraplan::apps::RESULTS_MARKER);
        std::string line;
        if (!std::getline(in, line) || line != "terraplan bench results")
            return m;
        m.valid = true;
        while (std::getline(in, line))
        {
            const auto space = line.find(' ');
            const std::string key = line.substr(0, space),
                              value = space == std::string::npos ? "" : line.substr(space + 1);
            if (key == "state")
                m.state = value;
            else if (key == "config")
                m.config = value;
            else if (key == "config_hash")
                m.configHash = value;
            else if (key == "shards")
                m.shards = static_cast<unsigned>(std::strtoul(value.c_str(), nullptr, 10));
            else if (key == "file")
                m.files.insert(value);
        }
        return m;
    }

    /** Every regular file under \e folder, relative to it (the marker excluded), sorted; other
        kinds of entries (links, devices) are returned too, so that they count as foreign. */
    std::vector<std::string> filesUnder(const fs::path &folder)
    {
        std::vector<std::string> out;
        for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it)
        {
            if (it->is_directory() && !it->is_symlink())
                continue;
            const std::string rel = fs::relative(it->path(), folder).string();
            if (rel != terraplan::apps::RESULTS_MARKER)
                out.push_back(rel);
        }
        std::sort(out.begin(), out.end());
        return out;
    }

    /** Whether \e inner is \e outer or lies inside it (both absolute and normal). */
    bool within(const fs::path &inner, const fs::path &outer)
    {
        auto o = outer.begin(), i = inner.begin();
        for (; o != outer.end(); ++o, ++i)
        {
            if (o->empty())
                continue;  // a trailing separator
            if (i == inner.end() || *i != *o)
                return false;
        }
        return true;
    }

    /** A live terraplan process: pid exists and its command is terraplan. */
    bool liveTerraplan(long pid)
    {
        if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM))
            return false;
        std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
        std::string name;
        std::getline(comm, name);
        return name.empty() || name.find("terraplan") != std::string::npos;
    }

    std::string lockHolder(int fd)
    {
        char buf[256] = {};
        const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
        std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
        while (!s.empty() && s.back() == '\n')
            s.pop_back();
        return s;
    }
}  // namespace

terraplan::apps::ResultsMarker terraplan::apps::readResultsMarker(const std::string &folder)
{
    return readMarker(folder);
}

terraplan::apps::ResultsFolder::ResultsFolder(const std::string &output, const ResultsIdentity &id, bool overwrite,
                                              bool removeStale)
    : output_(output), id_(id)
{
    while (output_.size() > 1 && output_.back() == '/')
        output_.pop_back();
    fs::path out = fs::absolute(output).lexically_normal();
    if (!out.has_filename())
        out = out.parent_path();
    const fs::path cwd = fs::current_path();
    if (output.empty() || out == out.root_path() || within(cwd, out))
        throw std::invalid_argument("results folder '" + output +
                                    "' is the current folder or one of its parents; give a new folder, e.g. "
                                    "--output results/run1");
    std::error_code ec;
    if (fs::exists(fs::symlink_status(out, ec)) && !fs::is_directory(fs::symlink_status(out, ec)))
        throw std::invalid_argument("results folder " + output +
                                    " exists and is not a folder; terraplan bench writes a new folder and replaces "
                                    "no file: give another --output");
    const fs::path parent = out.parent_path();
    if (!fs::is_directory(parent, ec))
        fs::create_directories(parent);
    const std::string name = out.filename().string();
    lockPath_ = (parent / (name + ".lock")).string();
    work_ = (parent / (name + ".running-" + std::to_string(::getpid()))).string();

    lock(false);
    try
    {
        checkExisting(overwrite);
        prepare(removeStale);
    }
    catch (...)
    {
        unlock(true);
        throw;
    }
}

void terraplan::apps::ResultsFolder::prepare(bool removeStale)
{
    const fs::path out = fs::absolute(output_).lexically_normal();
    const fs::path parent = out.parent_path();
    const std::string name = out.filename().string();

    // Running folders of runs that no longer live are stale: report them, or remove them.
    for (const auto &e : fs::directory_iterator(parent))
    {
        const std::string n = e.path().filename().string();
        const std::string prefix = name + ".running-";
        if (n.rfind(prefix, 0) != 0 || !e.is_directory() || e.path().string() == work_)
            continue;
        const long pid = std::strtol(n.c_str() + prefix.size(), nullptr, 10);
        if (liveTerraplan(pid) || !readMarker(e.path()).valid)
            continue;
        if (removeStale)
        {
            fs::remove_all(e.path());
            std::cerr << "terraplan: note: removed " << e.path().string() << ", left by a bench run that was killed"
                      << std::endl;
        }
        else
            std::cerr << "terraplan: note: " << e.path().string() << " was left by a bench run that was killed (pid "
                      << pid << " is gone); it holds no complete results: remove it, or run again with "
                      << "--remove-stale" << std::endl;
    }

    if (fs::exists(work_))
    {
        if (!readMarker(work_).valid)
            throw std::invalid_argument(work_ +
                                        " exists and was not written by terraplan; remove it or choose another "
                                        "--output");
        fs::remove_all(work_);  // a killed run's, whose pid this process now has
    }
    fs::create_directories(work_ + "/logs");
    writeMarker("running");
    // Shards of one experiment run side by side: the lock is taken again for the final merge.
    if (id_.shards > 1)
        unlock(false);
}

terraplan::apps::ResultsFolder::~ResultsFolder()
{
    std::error_code ec;
    if (!done_ && !work_.empty() && readMarker(work_).valid)
        fs::remove_all(work_, ec);
    unlock(true);
}

void terraplan::apps::ResultsFolder::unlock(bool removeFile)
{
    if (lockFd_ < 0)
        return;
    if (removeFile)
        ::unlink(lockPath_.c_str());  // while still held: a waiting run then retries on a new file
    ::close(lockFd_);
    lockFd_ = -1;
}

void terraplan::apps::ResultsFolder::lock(bool wait)
{
    for (int attempt = 0; attempt < 100; ++attempt)
    {
        const int fd = ::open(lockPath_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0)
            throw std::invalid_argument(lockPath_ + ": cannot create the lock file (" + std::strerror(errno) + ")");
        if (::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0)
        {
            // The holder writes its note just after taking the lock: give it a moment.
            std::string holder = lockHolder(fd);
            for (int tries = 0; holder.empty() && tries < 50; ++tries)
            {
                ::usleep(10000);
                holder = lockHolder(fd);
            }
            ::close(fd);
            const std::string shardTag = " shard-of " + id_.configHash + " " + std::to_string(id_.shards);
            if (id_.shards > 1 && holder.size() > shardTag.size() &&
                holder.compare(holder.size() - shardTag.size(), shardTag.size(), shardTag) == 0)
                return;  // another shard of this experiment: run beside it, merge in turn
            throw std::invalid_argument("results folder " + output_ + " is being written by another terraplan bench (" +
                                        (holder.empty() ? std::string("lock ") + lockPath_ : holder) +
                                        "); wait for it to finish or choose another --output");
        }
        // The lock file may have been removed (and made anew) by the run that held it before.
        struct stat held, now;
        if (::fstat(fd, &held) == 0 && ::stat(lockPath_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
            held.st_dev == now.st_dev)
        {
            const std::string who = "pid " + std::to_string(::getpid()) +
                                    (id_.shards > 1 ? " shard-of " + id_.configHash + " " + std::to_string(id_.shards)
                                                    : std::string(" whole run"));
            if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, who.data(), who.size(), 0) < 0)
            {
                // The lock holds without its note; the note only improves the message of others.
            }
            lockFd_ = fd;
            return;
        }
        ::close(fd);
    }
    throw std::invalid_argument(lockPath_ + ": cannot take the lock");
}

void terraplan::apps::ResultsFolder::checkExisting(bool overwrite)
{
    adds_ = false;
    std::error_code ec;
    if (!fs::exists(output_, ec))
        return;
    if (!fs::is_directory(output_, ec))
        throw std::invalid_argument("results folder " + output_ + " exists and is not a folder; give another --output");
    const Marker m = readMarker(output_);
    if (!m.valid || m.state != "complete")
        throw std::invalid_argument("results folder " + output_ + " exists and holds no terraplan results (no " +
                                    RESULTS_MARKER +
                                    " marker); terraplan replaces only folders it wrote: give another --output");
    for (const auto &f : filesUnder(output_))
        if (!m.files.count(f))
            throw std::invalid_argument("results folder " + output_ + " holds " + f +
                                        ", which terraplan did not write; move it away or give another --output");
    if (id_.shards > 1 && m.shards == id_.shards && m.configHash == id_.configHash)
    {
        adds_ = true;
        return;
    }
    if (!overwrite)
        throw std::invalid_argument(
            "results folder " + output_ +
            " exists (an earlier bench run's results); give --overwrite to replace it, or "
            "another --output" +
            (id_.shards > 1 ? " (it is not a folder of this experiment's " + std::to_string(id_.shards) + " shards)"
                            : std::string()));
}

void terraplan::apps::ResultsFolder::inherit(const std::vector<std::string> &rebuilt)
{
    if (id_.shards > 1 && lockFd_ < 0)
        lock(true);
    // Under the lock again: another shard may have made or changed the folder meanwhile.
    checkExisting(true);
    if (!adds_)
        return;
    const std::set<std::string> skip(rebuilt.begin(), rebuilt.end());
    for (const auto &f : readMarker(output_).files)
    {
        if (skip.count(f) || fs::exists(fs::path(work_) / f))
            continue;
        fs::create_directories((fs::path(work_) / f).parent_path());
        fs::copy_file(fs::path(output_) / f, fs::path(work_) / f);
    }
}

std::vector<std::string> terraplan::apps::ResultsFolder::logs() const
{
    std::vector<std::string> out;
    for (const auto &e : fs::directory_iterator(work_ + "/logs"))
        if (e.path().extension() == ".log")
            out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

void terraplan::apps::ResultsFolder::writeMarker(const std::string &state) const
{
    std::ostringstream s;
    s << "terraplan bench results\nstate " << state << "\nconfig " << id_.config << "\nconfig_hash " << id_.configHash
      << "\nshards " << id_.shards << "\n";
    if (state != "running")
        for (const auto &f : filesUnder(work_))
            s << "file " << f << "\n";
    std::ofstream out(fs::path(work_) / RESULTS_MARKER, std::ios::trunc);
    out << s.str();
    out.close();
    if (!out)
        throw std::runtime_error(work_ + "/" + RESULTS_MARKER + ": cannot write");
}

void terraplan::apps::ResultsFolder::commit()
{
    if (lockFd_ < 0)
        lock(true);
    writeMarker("complete");
    std::error_code ec;
    const bool replace = fs::exists(output_, ec);
    const std::string old = output_ + ".old-" + std::to_string(::getpid());
    if (replace)
    {
        checkExisting(true);  // nothing foreign arrived in it meanwhile
        fs::rename(output_, old);
    }
    try
    {
        fs::rename(work_, output_);
    }
    catch (const std::exception &)
    {
        if (replace)
            fs::rename(old, output_, ec);
        throw;
    }
    done_ = true;
    if (replace)
        fs::remove_all(old, ec);  // holds only files terraplan wrote (checked above)
    unlock(true);
}

std::string terraplan::apps::ResultsFolder::keepPartial()
{
    writeMarker("partial");
    const std::string partial = output_ + ".partial-" + std::to_string(::getpid());
    fs::rename(work_, partial);
    done_ = true;
    return partial;
}
