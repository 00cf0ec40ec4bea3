package io.github.cnl.bench;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import java.util.Locale;
import java.util.function.Consumer;

/**
 * Section 4 of the {@link TrustCensus}: a long run of one learner (3 perceptions, k_N 8, ε 0.05) on
 * two streams, a smooth function of uniform perceptions, and contradictory data (one perception
 * vector repeated, its oracle drawn uniformly over 10 ε so that consecutive values differ by more
 * than ε most of the time; and the same over 100 fixed vectors taken in turn). Reports the contexts at the end, the heap the learner holds after
 * garbage collection per context, and the time of 1000 cycles at the start and at the end.
 */
final class SoakCensus {

    private static final double EPSILON = 0.05;

    /** What one soak gave. */
    record Result(String stream, long cycles, int contexts, long heapBytes, double startMsPer1000,
            double endMsPer1000, double totalSeconds) {

        double bytesPerContext() {
            return contexts == 0 ? Double.NaN : (double) heapBytes / contexts;
        }
    }

    /** A stream of learning situations. */
    private interface Stream {
        void next(SeededRandom r, double[] p, double[] o);
    }

    private SoakCensus() {
    }

    /** The smooth function. */
    static Result smooth(long cycles, long seed) {
        return soak("smooth", cycles, seed, (r, p, o) -> {
            p[0] = r.nextDouble();
            p[1] = r.nextDouble();
            p[2] = r.nextDouble();
            o[0] = Math.sin(3 * p[0]) + p[1] * p[2];
        });
    }

    /** One perception vector, oracles spread over 10 ε. */
    static Result contradictory(long cycles, long seed) {
        return soak("contradictory", cycles, seed, (r, p, o) -> {
            p[0] = 0.25;
            p[1] = 0.5;
            p[2] = 0.75;
            o[0] = 10 * EPSILON * r.nextDouble();
        });
    }

    /** 100 fixed perception vectors in turn, each one's oracles spread over 10 ε. */
    static Result contradictoryPoints(long cycles, long seed) {
        double[][] points = new double[100][3];
        SeededRandom where = new SeededRandom(seed + 7);
        for (double[] point : points) {
            for (int i = 0; i < 3; i++) {
                point[i] = where.nextDouble();
            }
        }
        long[] k = {0};
        return soak("contradict-100", cycles, seed, (r, p, o) -> {
            System.arraycopy(points[(int) (k[0]++ % points.length)], 0, p, 0, 3);
            o[0] = 10 * EPSILON * r.nextDouble();
        });
    }

    private static Result soak(String name, long cycles, long seed, Stream stream) {
        long baseline = usedAfterGc();
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(3).errorMargin(EPSILON)
                .neighborhoodMultiplier(8).seed(seed).build());
        SeededRandom r = new SeededRandom(seed + 1);
        double[] p = new double[3];
        double[] o = new double[1];
        long t0 = System.nanoTime();
        long windowStart = t0;
        double first = Double.NaN;
        double last = Double.NaN;
        for (long k = 1; k <= cycles; k++) {
            stream.next(r, p, o);
            learner.learn(p, o);
            if (k % 1000 == 0) {
                long now = System.nanoTime();
                if (k == 1000) {
                    first = (now - windowStart) / 1e6;
                }
                last = (now - windowStart) / 1e6;
                windowStart = now;
            }
        }
        double total = (System.nanoTime() - t0) / 1e9;
        long used = usedAfterGc() - baseline;
        int contexts = learner.statistics().contextsAlive();
        Result result = new Result(name, cycles, contexts, used, first, last, total);
        if (learner.statistics().learningCycles() != cycles) {
            throw new IllegalStateException("the learner counts " + learner.statistics().learningCycles() + " cycles");
        }
        return result;
    }

    /** Heap in use after a few collections. */
    private static long usedAfterGc() {
        Runtime rt = Runtime.getRuntime();
        long used = Long.MAX_VALUE;
        for (int i = 0; i < 5; i++) {
            System.gc();
            try {
                Thread.sleep(50);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            used = Math.min(used, rt.totalMemory() - rt.freeMemory());
        }
        return used;
    }

    /** Prints the section's table. */
    static void print(Iterable<Result> results, Consumer<String> out) {
        out.accept(String.format(Locale.ROOT, "  %-14s %8s %9s %11s %9s %14s %12s %8s", "stream", "cycles", "contexts",
                "heap (MB)", "B/context", "ms/1000 start", "ms/1000 end", "total s"));
        for (Result r : results) {
            out.accept(String.format(Locale.ROOT, "  %-14s %8d %9d %11.1f %9.0f %14.1f %12.1f %8.1f", r.stream(),
                    r.cycles(), r.contexts(), r.heapBytes() / 1e6, r.bytesPerContext(), r.startMsPer1000(),
                    r.endMsPer1000(), r.totalSeconds()));
        }
    }
}
