package io.github.cnl.experiment;

import java.io.PrintWriter;
import java.io.Writer;
import java.util.Locale;
import java.util.Objects;
import java.util.function.LongSupplier;

/**
 * Progress of a run on standard error, in one of three styles. On a terminal, a bar redrawn in
 * place with a carriage return, at most five times a second, e.g.
 * {@code [#######.............]  35/100  35%  0:42 spent, ~1:18 left}. Off a terminal (a log file,
 * CI, a cluster job), one whole line every {@value #LINE_SECONDS} seconds and one at the end, e.g.
 * {@code sweep: 35/100 episodes (35%), 0.83/s, 0:42 spent, ~1:18 left}. Or nothing. Estimates
 * assume the episodes left take, on average, as long as those done.
 */
public final class Progress {

    /** Seconds between two lines off a terminal. */
    public static final int LINE_SECONDS = 5;

    private static final int WIDTH = 30;
    private static final long REDRAW_NANOS = 200_000_000L;

    /** How progress is shown. */
    public enum Style {
        /** Nothing. */
        NONE,
        /** A bar redrawn in place, for a terminal. */
        BAR,
        /** A line every few seconds, for a log. */
        LINES
    }

    private final PrintWriter out;
    private final Style style;
    private final LongSupplier clock;
    private final String label;
    private int total;
    private int done;
    private long startNanos;
    private long lastDrawNanos;
    private boolean drawn;
    private int drawnDone = -1;

    /**
     * A progress report on {@code out}, in {@code style}.
     *
     * @param out where to write
     * @param style how
     * @param clock a nanosecond clock, {@code System::nanoTime} outside tests
     * @param label what runs, at the start of each line, e.g. {@code sweep}
     */
    public Progress(PrintWriter out, Style style, LongSupplier clock, String label) {
        this.out = Objects.requireNonNull(out, "out");
        this.style = Objects.requireNonNull(style, "style");
        this.clock = Objects.requireNonNull(clock, "clock");
        this.label = Objects.requireNonNull(label, "label");
    }

    /**
     * A progress that shows nothing.
     *
     * @return the silent progress
     */
    public static Progress silent() {
        return new Progress(new PrintWriter(Writer.nullWriter()), Style.NONE, System::nanoTime, "");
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
     * @param count the number of episodes to run
     * @throws IllegalArgumentException if count is negative
     */
    public synchronized void start(int count) {
        if (count < 0) {
            throw new IllegalArgumentException("total must be >= 0, got " + count);
        }
        this.total = count;
        this.done = 0;
        this.startNanos = clock.getAsLong();
        this.lastDrawNanos = startNanos;
        if (count > 0 && style == Style.BAR) {
            draw(startNanos);
        }
    }

    /** Counts one finished episode and shows it if it is time to. */
    public synchronized void completed() {
        done++;
        long now = clock.getAsLong();
        long interval = style == Style.LINES ? LINE_SECONDS * 1_000_000_000L : REDRAW_NANOS;
        if ((style == Style.BAR && done >= total) || now - lastDrawNanos >= interval) {
            draw(now);
        }
    }

    /**
     * Shows the time spent while no episode finishes, if it is time to (a line every
     * {@value #LINE_SECONDS} seconds, the bar once a second), so that a long episode is never
     * silent.
     */
    public synchronized void tick() {
        long now = clock.getAsLong();
        long interval = style == Style.LINES ? LINE_SECONDS * 1_000_000_000L : 1_000_000_000L;
        if (style != Style.NONE && total > 0 && done < total && now - lastDrawNanos >= interval) {
            draw(now);
        }
    }

    /** Ends the bar's line, or writes the last line. */
    public synchronized void finish() {
        if (style == Style.BAR && drawn) {
            out.println();
            out.flush();
            drawn = false;
        } else if (style == Style.LINES && total > 0 && drawnDone != done) {
            draw(clock.getAsLong());
        }
    }

    /**
     * The bar as it would be drawn now.
     *
     * @return the bar, without carriage return
     */
    public synchronized String line() {
        return bar(clock.getAsLong());
    }

    /**
     * The log line as it would be written now.
     *
     * @return the line
     */
    public synchronized String logLine() {
        return logLine(clock.getAsLong());
    }

    private String bar(long now) {
        int filled = total == 0 ? WIDTH : (int) ((long) WIDTH * done / total);
        StringBuilder b = new StringBuilder("[");
        b.append("#".repeat(filled)).append(".".repeat(WIDTH - filled)).append("] ");
        String count = Integer.toString(total);
        b.append(" ".repeat(count.length() - Integer.toString(done).length())).append(done).append('/').append(count);
        b.append(String.format(Locale.ROOT, "  %3d%%", percent()));
        b.append("  ").append(times(now));
        return b.toString();
    }

    private String logLine(long now) {
        double seconds = (now - startNanos) / 1e9;
        String rate = seconds > 0 ? String.format(Locale.ROOT, "%.2f/s", done / seconds) : "-/s";
        return String.format(Locale.ROOT, "%s: %d/%d episodes (%d%%), %s, %s", label, done, total, percent(),
                rate, times(now));
    }

    private long percent() {
        return total == 0 ? 100 : 100L * done / total;
    }

    private String times(long now) {
        long spent = now - startNanos;
        String text = clockTime(spent) + " spent";
        if (done > 0 && done < total) {
            long left = (long) ((double) spent / done * (total - done));
            text += ", ~" + clockTime(left) + " left";
        }
        return text;
    }

    private void draw(long now) {
        lastDrawNanos = now;
        drawnDone = done;
        if (style == Style.BAR) {
            out.print("\r" + bar(now));
            drawn = true;
        } else if (style == Style.LINES) {
            out.println(logLine(now));
        }
        out.flush();
    }

    /**
     * Formats a duration as {@code m:ss}, or {@code h:mm:ss} from one hour on.
     *
     * @param nanos the duration
     * @return the text
     */
    public static String clockTime(long nanos) {
        long s = Math.max(0, Math.round(nanos / 1e9));
        long h = s / 3600;
        long m = s / 60 % 60;
        long sec = s % 60;
        return h > 0 ? String.format(Locale.ROOT, "%d:%02d:%02d", h, m, sec)
                : String.format(Locale.ROOT, "%d:%02d", m, sec);
    }
}
