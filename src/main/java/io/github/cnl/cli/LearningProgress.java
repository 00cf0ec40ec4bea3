package io.github.cnl.cli;

import io.github.cnl.experiment.Progress;
import java.io.PrintWriter;
import java.util.Locale;
import java.util.Objects;
import java.util.function.LongSupplier;

/**
 * Progress of a long learning run on standard error: nothing during its first
 * {@value #LINE_SECONDS} seconds, then one line every {@value #LINE_SECONDS} seconds, e.g.
 * {@code learn: 35000/100000 cycles (35%), 0:42 spent, ~1:18 left}, and a last line at the end if
 * any was written; nothing at all when quiet. A short run therefore prints nothing.
 */
final class LearningProgress {

    /** Seconds before the first line, and between two lines. */
    static final int LINE_SECONDS = 5;

    private static final long INTERVAL = LINE_SECONDS * 1_000_000_000L;

    private final PrintWriter err;
    private final boolean quiet;
    private final LongSupplier clock;
    private final String label;
    private long total;
    private long done;
    private long start;
    private long last;
    private boolean written;
    private long writtenDone = -1;

    /**
     * @param err where to write
     * @param quiet whether to write nothing
     * @param clock a nanosecond clock, {@code System::nanoTime} outside tests
     * @param label what runs, at the start of each line
     */
    LearningProgress(PrintWriter err, boolean quiet, LongSupplier clock, String label) {
        this.err = Objects.requireNonNull(err, "err");
        this.quiet = quiet;
        this.clock = Objects.requireNonNull(clock, "clock");
        this.label = Objects.requireNonNull(label, "label");
    }

    /** @param cycles the number of cycles the run will learn */
    void start(long cycles) {
        total = cycles;
        done = 0;
        written = false;
        start = clock.getAsLong();
        last = start;
    }

    /** Counts one learning cycle, and writes a line if it is time to. */
    void cycle() {
        done++;
        if (quiet || (done & 0xff) != 0) {
            return;
        }
        long now = clock.getAsLong();
        if (now - last >= INTERVAL) {
            write(now);
        }
    }

    /** Writes the last line if any line was written. */
    void finish() {
        if (written && !quiet && writtenDone != done) {
            write(clock.getAsLong());
        }
    }

    private void write(long now) {
        last = now;
        written = true;
        writtenDone = done;
        long spent = now - start;
        String line = String.format(Locale.ROOT, "%s: %d/%d cycles (%d%%), %s spent", label, done, total,
                total == 0 ? 100 : 100 * done / total, Progress.clockTime(spent));
        if (done > 0 && done < total) {
            line += ", ~" + Progress.clockTime((long) ((double) spent / done * (total - done))) + " left";
        }
        err.println(line);
        err.flush();
    }
}
