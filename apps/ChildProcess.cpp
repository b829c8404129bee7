#include "apps/ChildProcess.h"

#include "apps/Interrupt.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <poll.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
    int childPipe = -1;  // the write end, in the child only

    /** The child's side: the body, then _exit (no static destructors, no atexit handlers: they
        are the parent's, e.g. the removal of its temporary files). */
    [[noreturn]] void childMain(int writeEnd, pid_t parent, const std::function<void()> &body)
    {
        childPipe = writeEnd;
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent)  // the parent died before prctl
            _exit(71);
        terraplan::apps::quietInterrupts();  // the parent tells the user
        int code = 0;
        try
        {
            body();
        }
        catch (const std::exception &e)
        {
            std::cerr << "terraplan: error: " << e.what() << std::endl;
            code = 70;
        }
        catch (...)
        {
            code = 70;
        }
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        _exit(code);
    }

    /** Reads the pipe to its end, passing an interrupt on to the child once. If the pipe fails,
        the child is killed (it could block on a full pipe, and the parent wait for it forever). */
    std::string readAll(int readEnd, pid_t child)
    {
        std::string output;
        bool forwarded = false;
        char buffer[65536];
        while (true)
        {
            if (!forwarded && terraplan::apps::interruptSignal() != 0)
            {
                kill(child, terraplan::apps::interruptSignal());
                forwarded = true;
            }
            pollfd p{readEnd, POLLIN, 0};
            const int ready = poll(&p, 1, 50);
            if (ready < 0 && errno != EINTR)
            {
                kill(child, SIGKILL);
                break;
            }
            if (ready <= 0)
                continue;
            const ssize_t n = read(readEnd, buffer, sizeof buffer);
            if (n > 0)
                output.append(buffer, static_cast<std::size_t>(n));
            else if (n == 0)
                break;  // end of file: the child exited or closed its end
            else if (errno != EINTR)
            {
                kill(child, SIGKILL);
                break;
            }
        }
        return output;
    }
}  // namespace

terraplan::apps::ChildOutcome terraplan::apps::runInChild(const std::function<void()> &body)
{
    int fds[2];
    // Close-on-exec: a program the child starts (OMPL's Benchmark runs lscpu) must not hold the
    // write end, or the parent would wait for it too.
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("cannot make a pipe for a child process: ") + std::strerror(errno));
    // What is buffered now would be written twice, by both processes.
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0)
    {
        const int error = errno;
        close(fds[0]);
        close(fds[1]);
        throw std::runtime_error(std::string("cannot start a child process: ") + std::strerror(error));
    }
    if (pid == 0)
    {
        close(fds[0]);
        childMain(fds[1], parent, body);
    }
    close(fds[1]);
    ChildOutcome outcome;
    outcome.output = readAll(fds[0], pid);
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            throw std::runtime_error(std::string("cannot wait for a child process: ") + std::strerror(errno));
    if (WIFEXITED(status))
        outcome.exitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
        outcome.signal = WTERMSIG(status);
    return outcome;
}

void terraplan::apps::sendToParent(const std::string &bytes)
{
    if (childPipe < 0)
        throw std::logic_error("sendToParent outside runInChild");
    std::size_t done = 0;
    while (done < bytes.size())
    {
        const ssize_t n = write(childPipe, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            throw std::runtime_error(std::string("cannot write to the parent process: ") + std::strerror(errno));
        done += static_cast<std::size_t>(n);
    }
}

std::string terraplan::apps::describeEnd(const ChildOutcome &outcome)
{
    if (outcome.signal != 0)
        return "signal " + std::to_string(outcome.signal) + " (" + strsignal(outcome.signal) + ")";
    return "exit status " + std::to_string(outcome.exitCode);
}
