package io.github.cnl.experiment;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CompletionService;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorCompletionService;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Runs episodes of a study on a fixed pool of threads and hands each finished row to one sink,
 * always from the calling thread, in the order they finish; while none finishes, the progress
 * ticks every second ({@link Progress#tick()}). If an episode fails, the others are cancelled
 * and an {@link EpisodeFailure} is thrown; the rows handed over until then stay handed over.
 */
public final class SweepRunner {

    /** Receives finished rows, from one thread at a time. */
    @FunctionalInterface
    public interface RowSink {
        /**
         * Takes one finished row.
         *
         * @param row a finished episode
         * @throws IOException if the row cannot be stored
         */
        void accept(Row row) throws IOException;
    }

    private final EpisodeFunction function;
    private final int threads;

    /**
     * A runner of {@code function} on a pool of {@code threads} threads.
     *
     * @param function runs one episode
     * @param threads pool size, at least 1
     * @throws IllegalArgumentException if threads &lt; 1
     */
    public SweepRunner(EpisodeFunction function, int threads) {
        this.function = Objects.requireNonNull(function, "function");
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be >= 1, got " + threads);
        }
        this.threads = threads;
    }

    /**
     * Runs the episodes.
     *
     * @param episodes what to run, submitted in this order
     * @param sink receives each finished row
     * @param progress counts them
     * @throws IOException if the sink fails
     * @throws EpisodeFailure if an episode fails
     * @throws InterruptedException if the calling thread is interrupted while waiting
     */
    public void run(List<PlannedEpisode> episodes, RowSink sink, Progress progress)
            throws IOException, InterruptedException {
        progress.start(episodes.size());
        if (episodes.isEmpty()) {
            progress.finish();
            return;
        }
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, episodes.size()), daemons());
        try {
            CompletionService<Row> done = new ExecutorCompletionService<>(pool);
            List<PlannedEpisode> order = new ArrayList<>(episodes);
            for (PlannedEpisode planned : order) {
                done.submit(() -> {
                    try {
                        return Row.of(planned, function.run(planned.cell(), planned.seed()));
                    } catch (RuntimeException | Error e) {
                        throw new EpisodeFailure(planned, e);
                    }
                });
            }
            for (int i = 0; i < order.size(); i++) {
                Row row;
                try {
                    Future<Row> next;
                    while ((next = done.poll(1, TimeUnit.SECONDS)) == null) {
                        progress.tick();
                    }
                    row = next.get();
                } catch (ExecutionException e) {
                    Throwable cause = e.getCause();
                    throw cause instanceof EpisodeFailure f ? f : new IllegalStateException(cause);
                }
                sink.accept(row);
                progress.completed();
            }
        } finally {
            pool.shutdownNow();
            progress.finish();
        }
    }

    private static ThreadFactory daemons() {
        AtomicInteger count = new AtomicInteger();
        return task -> {
            Thread t = new Thread(task, "cnl-sweep-" + count.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
    }
}
