// The viewer's standard-input commands: whole lines only, never a wait, and nothing once the
// input has ended.
#if !defined(_WIN32)
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <unistd.h>

#include "app/viewer_commands.hpp"

namespace shadelab {
namespace {

// Puts the read end of a pipe on standard input for the test's lifetime.
class PipeOnStdin {
  public:
    PipeOnStdin() {
        int ends[2];
        EXPECT_EQ(::pipe(ends), 0);
        saved_ = ::dup(STDIN_FILENO);
        ::dup2(ends[0], STDIN_FILENO);
        ::close(ends[0]);
        writer_ = ends[1];
    }
    ~PipeOnStdin() {
        closeWriter();
        ::dup2(saved_, STDIN_FILENO);
        ::close(saved_);
    }
    PipeOnStdin(const PipeOnStdin&) = delete;
    PipeOnStdin& operator=(const PipeOnStdin&) = delete;

    void write(const std::string& text) {
        EXPECT_EQ(::write(writer_, text.data(), text.size()), ssize_t(text.size()));
    }
    void closeWriter() {
        if (writer_ >= 0) {
            ::close(writer_);
            writer_ = -1;
        }
    }

  private:
    int saved_ = -1;
    int writer_ = -1;
};

using Lines = std::vector<std::string>;

TEST(ViewerCommands, ReturnsWholeLinesWithoutWaiting) {
    PipeOnStdin input;
    ViewerCommands commands(true);
    EXPECT_EQ(commands.poll(), Lines{});  // nothing written yet: returns at once
    input.write("load a b.obj\nstats\r\n\npart");
    EXPECT_EQ(commands.poll(), (Lines{"load a b.obj", "stats"}));
    EXPECT_EQ(commands.poll(), Lines{});  // "part" waits for its line end
    input.write("ial\n");
    EXPECT_EQ(commands.poll(), Lines{"partial"});
    input.closeWriter();
    EXPECT_EQ(commands.poll(), Lines{});
    EXPECT_EQ(commands.poll(), Lines{});  // ended: no more reads
}

TEST(ViewerCommands, DisabledReadsNothing) {
    PipeOnStdin input;
    input.write("stats\n");
    ViewerCommands commands(false);
    EXPECT_EQ(commands.poll(), Lines{});
}

}  // namespace
}  // namespace shadelab
#endif  // !defined(_WIN32)
