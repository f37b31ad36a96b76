#include "experiment/ChildProcess.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace ompl_dirt::benchmark
{
    namespace
    {
        // The child's answer: one status byte, then the text.
        constexpr char kAnswered = 'A', kFailed = 'F';

        std::runtime_error systemError(const std::string &what)
        {
            return std::runtime_error(what + ": " + std::strerror(errno));
        }

        /// Writes all of `text` to `fd`; false when the pipe broke.
        bool writeAll(int fd, const std::string &text)
        {
            std::size_t written = 0;
            while (written < text.size())
            {
                const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    return false;
                written += static_cast<std::size_t>(n);
            }
            return true;
        }

        std::string readAll(int fd)
        {
            std::string text;
            char buffer[4096];
            for (;;)
            {
                const ssize_t n = ::read(fd, buffer, sizeof buffer);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    return text;
                text.append(buffer, static_cast<std::size_t>(n));
            }
        }

        [[noreturn]] void answerAndExit(int fd, const std::function<std::string()> &work)
        {
            std::string answer;
            try
            {
                answer = kAnswered + work();
            }
            catch (const std::exception &e)
            {
                answer = kFailed + std::string(e.what());
            }
            catch (...)
            {
                answer = kFailed + std::string("unexpected error");
            }
            const bool sent = writeAll(fd, answer);
            ::close(fd);
            // _exit: the parent's atexit handlers and static destructors are the parent's, not the child's.
            std::fflush(nullptr);
            ::_exit(sent ? 0 : 1);
        }
    }  // namespace

    std::string runInChildProcess(const std::function<std::string()> &work)
    {
        int fds[2];
        if (::pipe(fds) != 0)
            throw systemError("cannot make a pipe to a child process");
        const pid_t child = ::fork();
        if (child < 0)
        {
            ::close(fds[0]);
            ::close(fds[1]);
            throw systemError("cannot start a child process");
        }
        if (child == 0)
        {
            ::close(fds[0]);
            answerAndExit(fds[1], work);
        }
        ::close(fds[1]);
        const std::string answer = readAll(fds[0]);
        ::close(fds[0]);
        int status = 0;
        while (::waitpid(child, &status, 0) < 0)
            if (errno != EINTR)
                throw systemError("cannot wait for the child process");
        if (WIFSIGNALED(status))
        {
            const int signal = WTERMSIG(status);
            const char *name = ::strsignal(signal);
            throw std::runtime_error("the child process was ended by signal " + std::to_string(signal) + " (" +
                                     (name != nullptr ? name : "unknown") + ")");
        }
        if (answer.empty() || (answer[0] != kAnswered && answer[0] != kFailed))
            throw std::runtime_error("the child process exited (status " + std::to_string(WEXITSTATUS(status)) +
                                     ") without an answer");
        if (answer[0] == kFailed)
            throw std::runtime_error(answer.substr(1));
        return answer.substr(1);
    }
}  // namespace ompl_dirt::benchmark
