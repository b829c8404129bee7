#include "apps/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
    /** "name.tmp<pid>.ext" next to \e finalPath (extension kept for writers that go by it). */
    std::string temporaryName(const std::string &finalPath, const std::string &tag)
    {
        const auto slash = finalPath.find_last_of('/');
        const auto dot = finalPath.find_last_of('.');
        const bool hasExt = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
        const std::string stem = hasExt ? finalPath.substr(0, dot) : finalPath;
        const std::string ext = hasExt ? finalPath.substr(dot) : "";
        return stem + "." + tag + std::to_string(::getpid()) + ext;
    }

    std::string systemReason(int err)
    {
        std::string why = std::strerror(err);
        if (!why.empty())
            why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
        return why;
    }

    std::string folderOf(const std::string &path)
    {
        const auto slash = path.find_last_of('/');
        return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    }

    /** The same file: equal normalised paths, or (when both exist) the same inode. */
    bool sameFile(const std::string &a, const std::string &b)
    {
        std::error_code ec;
        if (fs::exists(a, ec) && fs::exists(b, ec))
            return fs::equivalent(a, b, ec);
        return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
    }
}  // namespace

terraplan::apps::OutputSet::~OutputSet()
{
    if (!committed_)
        for (const auto &f : files_)
            std::remove(f.temporary.c_str());
}

std::string terraplan::apps::OutputSet::add(const std::string &finalPath)
{
    files_.push_back({temporaryName(finalPath, "tmp"), finalPath, ""});
    return files_.back().temporary;
}

void terraplan::apps::OutputSet::write(const std::string &finalPath, const std::string &bytes)
{
    writeFileBytes(add(finalPath), bytes, finalPath);
}

void terraplan::apps::OutputSet::commit()
{
    for (std::size_t i = 0; i < files_.size(); ++i)
    {
        auto &f = files_[i];
        int err = 0;
        // Keep the file this one replaces (a second name for it) until every rename succeeded.
        if (::access(f.final.c_str(), F_OK) == 0)
        {
            f.backup = temporaryName(f.final, "old");
            if (::link(f.final.c_str(), f.backup.c_str()) != 0)
                err = errno;
        }
        if (err == 0 && std::rename(f.temporary.c_str(), f.final.c_str()) != 0)
            err = errno;
        if (err != 0)
        {
            // All or nothing: take back the files already renamed into place, restoring what
            // they replaced (the destructor removes the temporary files left).
            if (!f.backup.empty())
                std::remove(f.backup.c_str());
            for (std::size_t j = 0; j < i; ++j)
            {
                if (files_[j].backup.empty())
                    std::remove(files_[j].final.c_str());
                else
                    std::rename(files_[j].backup.c_str(), files_[j].final.c_str());
            }
            throw std::runtime_error(f.final + ": cannot write (" + systemReason(err) + ")");
        }
    }
    for (const auto &f : files_)
        if (!f.backup.empty())
            std::remove(f.backup.c_str());
    committed_ = true;
}

void terraplan::apps::checkOutputs(const std::vector<std::pair<std::string, std::string>> &outputs,
                                   const std::vector<std::pair<std::string, std::string>> &inputs)
{
    for (std::size_t i = 0; i < outputs.size(); ++i)
    {
        const auto &[option, path] = outputs[i];
        if (path.empty())
            continue;
        std::error_code ec;
        if (fs::is_directory(path, ec))
            throw std::invalid_argument(option + " " + path + ": is a folder; give a file name");
        if (path.back() == '/')
            throw std::invalid_argument(option + " " + path + ": give a file name, not a folder");
        const std::string dir = folderOf(path);
        if (::access(dir.c_str(), W_OK) != 0)
            throw std::invalid_argument(option + " " + path + ": folder " + dir + " does not exist or is not writable");
        if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
            throw std::invalid_argument(option + " " + path + ": exists and is not a regular file");
        for (std::size_t j = 0; j < i; ++j)
            if (!outputs[j].second.empty() && sameFile(path, outputs[j].second))
                throw std::invalid_argument(option + " " + path + " and " + outputs[j].first + " " + outputs[j].second +
                                            " name the same file; give each output its own");
        for (const auto &[inOption, inPath] : inputs)
            if (!inPath.empty() && sameFile(path, inPath))
                throw std::invalid_argument(option + " " + path + " is the input " + inOption + " " + inPath +
                                            "; terraplan does not write over its inputs");
    }
}

void terraplan::apps::writeFileBytes(const std::string &path, const std::string &bytes, const std::string &shownAs)
{
    const std::string name = shownAs.empty() ? path : shownAs;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
        throw std::runtime_error(name + ": cannot write (" + systemReason(errno) + ")");
    std::size_t done = 0;
    int err = 0;
    while (done < bytes.size())
    {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
        {
            err = n < 0 ? errno : ENOSPC;
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    // Delayed allocation: a full disk may only show at fsync or close.
    if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS)
        err = errno;
    if (::close(fd) != 0 && err == 0)
        err = errno;
    if (err != 0)
    {
        std::remove(path.c_str());
        throw std::runtime_error(name + ": cannot write (" + systemReason(err) + ")");
    }
}

void terraplan::apps::writeText(const std::string &path, const std::string &text)
{
    writeFileBytes(path, text);
}
