package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

class ProgressTest {

    private static final long SECOND = 1_000_000_000L;

    @Test
    void line_showsCountPercentSpentAndEstimate() {
        AtomicLong now = new AtomicLong();
        Progress p = new Progress(new PrintWriter(new StringWriter()), Progress.Style.BAR, now::get, "sweep");
        p.start(4);
        now.set(30 * SECOND);
        p.completed();
        // one of four done in 30 s: three left at 30 s each
        assertEquals("[#######.......................] 1/4   25%  0:30 spent, ~1:30 left", p.line());
    }

    @Test
    void tick_whileALongEpisodeRuns_writesALineEveryFewSeconds() {
        StringWriter out = new StringWriter();
        AtomicLong now = new AtomicLong();
        Progress p = new Progress(new PrintWriter(out), Progress.Style.LINES, now::get, "run");
        p.start(1);
        now.set(2 * SECOND);
        p.tick();
        assertEquals("", out.toString(), "not yet time");
        now.set(Progress.LINE_SECONDS * SECOND);
        p.tick();
        now.set(Progress.LINE_SECONDS * SECOND + 1);
        p.tick();
        assertEquals("run: 0/1 episodes (0%), 0.00/s, 0:05 spent" + System.lineSeparator(), out.toString());
    }

    @Test
    void line_whenDone_hasNoEstimate() {
        AtomicLong now = new AtomicLong();
        Progress p = new Progress(new PrintWriter(new StringWriter()), Progress.Style.BAR, now::get, "sweep");
        p.start(2);
        p.completed();
        now.set(3725 * SECOND);
        p.completed();
        assertEquals("[##############################] 2/2  100%  1:02:05 spent", p.line());
    }

    @Test
    void enabled_drawsWithCarriageReturnsAndEndsTheLine() {
        StringWriter out = new StringWriter();
        AtomicLong now = new AtomicLong();
        Progress p = new Progress(new PrintWriter(out), Progress.Style.BAR, now::get, "sweep");
        p.start(2);
        now.set(SECOND);
        p.completed();
        now.set(2 * SECOND);
        p.completed();
        p.finish();
        String text = out.toString();
        assertTrue(text.startsWith("\r["), text);
        assertTrue(text.endsWith("2/2  100%  0:02 spent" + System.lineSeparator()), text);
    }

    @Test
    void disabled_printsNothing() {
        StringWriter out = new StringWriter();
        Progress p = new Progress(new PrintWriter(out), Progress.Style.NONE, System::nanoTime, "sweep");
        p.start(3);
        p.completed();
        p.finish();
        assertEquals("", out.toString());
    }

    @Test
    void redraw_isThrottled() {
        StringWriter out = new StringWriter();
        AtomicLong now = new AtomicLong();
        Progress p = new Progress(new PrintWriter(out), Progress.Style.BAR, now::get, "sweep");
        p.start(100);
        for (int i = 0; i < 50; i++) {
            p.completed();
        }
        assertEquals(1, out.toString().chars().filter(c -> c == '\r').count());
    }

    @Test
    void lines_offATerminal_oneWholeLineEveryFewSecondsAndOneAtTheEnd() {
        StringWriter out = new StringWriter();
        AtomicLong now = new AtomicLong();
        Progress p = new Progress(new PrintWriter(out), Progress.Style.LINES, now::get, "compare");
        p.start(10);
        for (int i = 1; i <= 10; i++) {
            now.set(i * SECOND);
            p.completed();
        }
        p.finish();
        List<String> lines = out.toString().lines().toList();
        assertEquals(List.of("compare: 5/10 episodes (50%), 1.00/s, 0:05 spent, ~0:05 left",
                "compare: 10/10 episodes (100%), 1.00/s, 0:10 spent"), lines);
        assertTrue(out.toString().indexOf('\r') < 0, "no carriage return in a log");
    }
}
