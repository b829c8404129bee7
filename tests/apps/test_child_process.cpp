// Runs in child processes (apps/ChildProcess.h) and what they send back (apps/RunTransfer.h): a
// crash, an abort or a kill ends the child only; the answer arrives whole, however long; a
// transfer decodes to what was encoded, and a cut one is refused.

#include "apps/ChildProcess.h"
#include "apps/RunTransfer.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <sstream>
#include <cstdlib>
#include <stdexcept>
#include <string>

using terraplan::apps::ChildOutcome;
using terraplan::apps::runInChild;
using terraplan::apps::sendToParent;

TEST(ChildProcess, TheAnswerArrivesWholeWhateverItsSize)
{
    std::string big(5 << 20, 'x');  // more than a pipe holds: the parent reads while the child writes
    for (std::size_t i = 0; i < big.size(); i += 4099)
        big[i] = static_cast<char>(i % 251);
    const ChildOutcome end = runInChild(
        [&]
        {
            sendToParent(big.substr(0, 1000));
            sendToParent(big.substr(1000));
        });
    EXPECT_TRUE(end.finished());
    EXPECT_EQ(end.exitCode, 0);
    EXPECT_EQ(end.signal, 0);
    EXPECT_EQ(end.output.size(), big.size());
    EXPECT_TRUE(end.output == big);
}

TEST(ChildProcess, ACrashEndsTheChildOnly)
{
    // Not null, which UndefinedBehaviorSanitizer would report first: an address never mapped.
    int *volatile nowhere = reinterpret_cast<int *>(std::uintptr_t{16});
    const ChildOutcome segv = runInChild(
        [&]
        {
            sendToParent("half an answer");
            *nowhere = 1;  // a real segmentation fault, as inside a planner
        });
    EXPECT_FALSE(segv.finished());
    EXPECT_EQ(segv.output, "half an answer");
#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer reports the fault and exits with status 1
    EXPECT_EQ(segv.signal, SIGSEGV);
    EXPECT_EQ(terraplan::apps::describeEnd(segv), "signal 11 (Segmentation fault)");
#endif

    const ChildOutcome abrt = runInChild([] { std::abort(); });
    EXPECT_EQ(abrt.signal, SIGABRT);
    const ChildOutcome killed = runInChild([] { raise(SIGKILL); });  // as the out-of-memory killer
    EXPECT_EQ(killed.signal, SIGKILL);
    EXPECT_FALSE(killed.finished());
}

TEST(ChildProcess, ExitsAndExceptionsAreExitStatuses)
{
    const ChildOutcome thrown = runInChild([] { throw std::runtime_error("no map"); });
    EXPECT_EQ(thrown.exitCode, 70);
    EXPECT_EQ(thrown.signal, 0);
    EXPECT_FALSE(thrown.finished());
    EXPECT_EQ(terraplan::apps::describeEnd(thrown), "exit status 70");
    const ChildOutcome exited = runInChild([] { _exit(3); });
    EXPECT_EQ(exited.exitCode, 3);
}

TEST(ChildProcess, TheChildWorksOnACopy)
{
    int value = 1;
    const ChildOutcome end = runInChild(
        [&]
        {
            value = 2;
            sendToParent(std::to_string(value));
        });
    EXPECT_EQ(end.output, "2");
    EXPECT_EQ(value, 1);
}

TEST(ChildProcess, SendingOutsideAChildIsAnError)
{
    EXPECT_THROW(sendToParent("x"), std::logic_error);
}

namespace
{
    terraplan::apps::RunTransfer sampleTransfer(const ompl::base::SpaceInformationPtr &si)
    {
        terraplan::apps::RunTransfer t;
        t.run = {{"time REAL", "0.10000000000000001"}, {"status ENUM", "6"}, {"odd: key\n", "a; b\nc:d"}};
        t.common = {{"range", "20"}, {"", ""}};
        t.progressNames = {"best cost REAL", "time REAL", ""};
        t.progress = ompl::tools::Benchmark::RunProgressData{{{"best cost REAL", "inf"}, {"time REAL", "0.05"}},
                                                             {{"best cost REAL", "361.5"}, {"time REAL", "0.1"}}};
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si);
        ompl::base::ScopedState<ompl::base::SE2StateSpace> s(si);
        s->setXY(1.25, -3.5);
        s->setYaw(0.1);
        path->append(s.get());
        s->setXY(1e-300, 7.0 / 3.0);
        s->setYaw(-3.0);
        path->append(s.get());
        t.best = terraplan::apps::BestPath{355.71769500000001, {{1.25, -3.5}, {1e-300, 7.0 / 3.0}}, 4, path};
        t.saved = {{2, 4, {{0.5, 0.5}}, {}}, {2, 5, {{1, 2}, {3, 4}}, {0.25, -0.25}}};
        return t;
    }

    ompl::base::SpaceInformationPtr se2()
    {
        auto space = std::make_shared<ompl::base::SE2StateSpace>();
        ompl::base::RealVectorBounds b(2);
        b.setLow(-10);
        b.setHigh(10);
        space->setBounds(b);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setup();  // copyToReals and copyFromReals need the space's value locations
        return si;
    }
}  // namespace

TEST(RunTransfer, DecodesToWhatWasEncoded)
{
    const auto si = se2();
    const auto t = sampleTransfer(si);
    const auto back = terraplan::apps::decodeRunTransfer(terraplan::apps::encodeRunTransfer(t), si);
    EXPECT_EQ(back.run, t.run);
    EXPECT_EQ(back.common, t.common);
    EXPECT_EQ(back.progressNames, t.progressNames);
    ASSERT_TRUE(back.progress);
    EXPECT_EQ(*back.progress, *t.progress);
    ASSERT_TRUE(back.best);
    EXPECT_EQ(back.best->cost, t.best->cost);  // bit for bit
    EXPECT_EQ(back.best->points, t.best->points);
    EXPECT_EQ(back.best->run, 4u);
    ASSERT_TRUE(back.best->path);
    ASSERT_EQ(back.best->path->getStateCount(), 2u);
    for (std::size_t i = 0; i < 2; ++i)
    {
        std::ostringstream a, b;
        si->printState(back.best->path->getState(i), a);
        si->printState(t.best->path->getState(i), b);
        EXPECT_TRUE(si->equalStates(back.best->path->getState(i), t.best->path->getState(i))) << a.str() << b.str();
    }
    ASSERT_EQ(back.saved.size(), 2u);
    EXPECT_EQ(back.saved[1].planner, 2u);
    EXPECT_EQ(back.saved[1].run, 5u);
    EXPECT_EQ(back.saved[1].points, t.saved[1].points);
    EXPECT_EQ(back.saved[1].yaws, t.saved[1].yaws);
    EXPECT_TRUE(back.saved[0].yaws.empty());

    terraplan::apps::RunTransfer bare;  // a run that found nothing and reports no progress
    bare.run = {{"status ENUM", "4"}};
    const auto none = terraplan::apps::decodeRunTransfer(terraplan::apps::encodeRunTransfer(bare), si);
    EXPECT_FALSE(none.progress);
    EXPECT_FALSE(none.best);
    EXPECT_TRUE(none.saved.empty());
    EXPECT_EQ(none.run, bare.run);
}

TEST(RunTransfer, ACutOrGarbledTransferIsRefused)
{
    const auto si = se2();
    const std::string bytes = terraplan::apps::encodeRunTransfer(sampleTransfer(si));
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, bytes.size() / 3, bytes.size() - 1})
        EXPECT_THROW(terraplan::apps::decodeRunTransfer(bytes.substr(0, n), si), std::runtime_error) << n;
    EXPECT_THROW(terraplan::apps::decodeRunTransfer(bytes + "1\n", si), std::runtime_error);
    EXPECT_THROW(terraplan::apps::decodeRunTransfer("x\n" + bytes.substr(2), si), std::runtime_error);
}
