#ifndef TERRAPLAN_APPS_ATOMIC_FILE_H
#define TERRAPLAN_APPS_ATOMIC_FILE_H

#include <string>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief Output files written under temporary names and renamed into place together by
            commit(), all or nothing: if any rename fails, the files already renamed are taken
            back and the files they replaced are restored. Destroyed uncommitted, it removes its
            temporary files: nothing half-written is left and nothing of the user's is lost. */
        class OutputSet
        {
        public:
            OutputSet() = default;
            OutputSet(const OutputSet &) = delete;
            OutputSet &operator=(const OutputSet &) = delete;
            ~OutputSet();

            /** \brief A temporary path next to \e finalPath for a writer that needs a path (same
                extension, so image writers pick the right format). */
            std::string add(const std::string &finalPath);
            /** \brief Write \e bytes to a temporary file for \e finalPath now; a failure throws
                std::runtime_error naming \e finalPath and the cause (e.g. no space left on device). */
            void write(const std::string &finalPath, const std::string &bytes);
            /** \brief Rename every temporary file to its final path (all or nothing). */
            void commit();

        private:
            struct File
            {
                std::string temporary, final, backup;  // backup: the file it replaced, while committing
            };
            std::vector<File> files_;
            bool committed_{false};
        };

        /** \brief Refuses, before any work, outputs that would lose something: an output that is a
            folder, two outputs naming one file (also through links), an output naming an input
            file, an output whose folder does not exist or is not writable. \e outputs and \e inputs
            are (option, path) pairs, e.g. ("--path", "p.csv"); empty paths are skipped. Throws
            std::invalid_argument naming the option and the file. */
        void checkOutputs(const std::vector<std::pair<std::string, std::string>> &outputs,
                          const std::vector<std::pair<std::string, std::string>> &inputs);

        /** \brief Write \e bytes to \e path (created or truncated); a failure throws
            std::runtime_error naming \e shownAs (default \e path) and the system's reason. */
        void writeFileBytes(const std::string &path, const std::string &bytes, const std::string &shownAs = "");

        /** \brief Write \e text to \e path; throws std::runtime_error naming the file on failure. */
        void writeText(const std::string &path, const std::string &text);
    }  // namespace apps
}  // namespace terraplan

#endif
