package io.github.cnl.experiment;

import java.io.PrintWriter;
import java.util.Objects;
import java.util.function.LongSupplier;

/**
 * A one-line progress bar with the time spent and an estimate of the time left, redrawn in place
 * with a carriage return, e.g. {@code [#######.............]  35/100  35%  0:42 spent, ~1:18 left}.
 * The estimate assumes the experiences left take, on average, as long as those done. Redraws at
 * most five times a second; a disabled progress prints nothing.
 */
public final class Progress {

    private static final int WIDTH = 30;
    private static final long REDRAW_NANOS = 200_000_000L;

    private final PrintWriter out;
    private final boolean enabled;
    private final LongSupplier clock;
    private int total;
    private int done;
    private long startNanos;
    private long lastDrawNanos;
    private boolean drawn;

    /**
     * @param out where to draw
     * @param enabled whether to draw at all
     * @param clock a nanosecond clock, {@code System::nanoTime} outside tests
     */
    public Progress(PrintWriter out, boolean enabled, LongSupplier clock) {
        this.out = Objects.requireNonNull(out, "out");
        this.enabled = enabled;
        this.clock = Objects.requireNonNull(clock, "clock");
    }

    /**
     * A progress that draws nothing.
     *
     * @return the silent progress
     */
    public static Progress silent() {
        return new Progress(new PrintWriter(java.io.Writer.nullWriter()), false, System::nanoTime);
    }

    /**
     * Whether the process's standard streams are attached to a terminal, where a bar that redraws
     * itself makes sense (not in a log file).
     *
     * @return true when a console is attached
     */
    public static boolean terminalAttached() {
        return System.console() != null;
    }

    /**
     * Starts counting.
     *
     * @param total the number of experiences to run
     * @throws IllegalArgumentException if total is negative
     */
    public synchronized void start(int total) {
        if (total < 0) {
            throw new IllegalArgumentException("total must be >= 0, got " + total);
        }
        this.total = total;
        this.done = 0;
        this.startNanos = clock.getAsLong();
        this.lastDrawNanos = startNanos;
        if (total > 0) {
            draw(startNanos);
        }
    }

    /** Counts one finished experience and redraws if it is time to. */
    public synchronized void completed() {
        done++;
        long now = clock.getAsLong();
        if (done >= total || now - lastDrawNanos >= REDRAW_NANOS) {
            draw(now);
        }
    }

    /** Ends the line if a bar was drawn. */
    public synchronized void finish() {
        if (enabled && drawn) {
            out.println();
            out.flush();
            drawn = false;
        }
    }

    /**
     * The bar as it would be drawn now.
     *
     * @return the line, without carriage return
     */
    public synchronized String line() {
        return line(clock.getAsLong());
    }

    private String line(long now) {
        int filled = total == 0 ? WIDTH : (int) ((long) WIDTH * done / total);
        StringBuilder b = new StringBuilder("[");
        b.append("#".repeat(filled)).append(".".repeat(WIDTH - filled)).append("] ");
        String count = Integer.toString(total);
        b.append(" ".repeat(count.length() - Integer.toString(done).length())).append(done).append('/').append(count);
        b.append(String.format(java.util.Locale.ROOT, "  %3d%%", total == 0 ? 100 : 100L * done / total));
        long spent = now - startNanos;
        b.append("  ").append(clockTime(spent)).append(" spent");
        if (done > 0 && done < total) {
            long left = (long) ((double) spent / done * (total - done));
            b.append(", ~").append(clockTime(left)).append(" left");
        }
        return b.toString();
    }

    private void draw(long now) {
        lastDrawNanos = now;
        if (!enabled) {
            return;
        }
        out.print("\r" + line(now));
        out.flush();
        drawn = true;
    }

    /**
     * Formats a duration as {@code m:ss}, or {@code h:mm:ss} from one hour on.
     *
     * @param nanos the duration
     * @return the text
     */
    static String clockTime(long nanos) {
        long s = Math.max(0, Math.round(nanos / 1e9));
        long h = s / 3600;
        long m = s / 60 % 60;
        long sec = s % 60;
        return h > 0 ? String.format(java.util.Locale.ROOT, "%d:%02d:%02d", h, m, sec)
                : String.format(java.util.Locale.ROOT, "%d:%02d", m, sec);
    }
}
