#ifndef TERRAPLAN_APPS_RESULTS_FOLDER_H
#define TERRAPLAN_APPS_RESULTS_FOLDER_H

#include <set>
#include <string>
#include <vector>

namespace terraplan
{
    namespace apps
    {
        /** \brief What a results folder holds: written in its marker file, compared when a shard
            adds to a folder. */
        struct ResultsIdentity
        {
            std::string config;      ///< the config file, as given
            std::string configHash;  ///< of the config file's bytes: shards of one experiment agree
            unsigned shards{1};      ///< N of --shard I/N (1: not sharded)
            unsigned shard{1};       ///< I of --shard I/N
        };

        /** \brief The results folder of one `terraplan bench` run, which never loses anything of
            the user's:
            - an existing path is refused unless it is a results folder that terraplan wrote (its
              marker file, .terraplan-bench, lists every file terraplan put there) and either
              --overwrite is given or the run is a shard of the same sharded experiment (then
              the shard adds its logs); the current folder, its parents, regular files and
              folders holding files terraplan did not write are refused always;
            - OUT.lock (flock) keeps two runs from writing one folder: a second whole run is
              refused at once; shards of one experiment run side by side and take turns at the
              end, each adding its logs to what the folder holds then;
            - the work goes to OUT.running-PID and takes the final name only when complete;
              interrupted, it becomes OUT.partial-PID (keepPartial); killed, the running folder is
              reported as stale by the next run into OUT (and removed with --remove-stale).
            Errors throw std::invalid_argument naming the folder. */
        class ResultsFolder
        {
        public:
            /** \brief Check \e output, take the lock, report (or remove) stale running folders,
                create the working folder. */
            ResultsFolder(const std::string &output, const ResultsIdentity &id, bool overwrite, bool removeStale);
            ResultsFolder(const ResultsFolder &) = delete;
            ResultsFolder &operator=(const ResultsFolder &) = delete;
            /** \brief Uncommitted: removes the working folder (only ever ours). Releases the lock. */
            ~ResultsFolder();

            /** \brief The folder to write into (OUT.running-PID). */
            const std::string &work() const { return work_; }
            /** \brief The final path, as given. */
            const std::string &output() const { return output_; }

            /** \brief For a shard: wait for the lock, then copy into the working folder every file
                the existing folder holds that this run does not rebuild (other shards' logs and
                pictures). \e rebuilt are file names relative to the folder that this run writes
                itself. A no-op for a run that does not add to an existing folder. */
            void inherit(const std::vector<std::string> &rebuilt);
            /** \brief The logs now in the working folder (logs/ *.log), sorted. */
            std::vector<std::string> logs() const;
            /** \brief The working folder becomes the output (replacing the old results folder, if
                any, only after the new one is complete). */
            void commit();
            /** \brief The working folder becomes OUT.partial-PID (marked partial); returns its path. */
            std::string keepPartial();

        private:
            void lock(bool wait);
            /** \brief Releases the lock if held; \e removeFile: the lock file too. */
            void unlock(bool removeFile);
            void checkExisting(bool overwrite);
            void prepare(bool removeStale);
            void writeMarker(const std::string &state) const;

            std::string output_, work_, lockPath_;
            ResultsIdentity id_;
            int lockFd_{-1};
            bool adds_{false};  // a shard adding to an existing folder of the same experiment
            bool done_{false};
        };

        /** \brief The marker file's name inside a results folder. */
        extern const char *const RESULTS_MARKER;

        /** \brief What a results folder's marker file says. */
        struct ResultsMarker
        {
            bool valid{false};            ///< the folder has a marker of ours
            std::string state;            ///< running, partial or complete
            std::string config;           ///< the config file, as given to the run
            std::string configHash;       ///< see ResultsIdentity
            unsigned shards{1};           ///< N of --shard I/N
            std::set<std::string> files;  ///< every file terraplan wrote there, relative to it
        };

        /** \brief The marker of \e folder (not valid if it has none of ours). */
        ResultsMarker readResultsMarker(const std::string &folder);
    }  // namespace apps
}  // namespace terraplan

#endif
