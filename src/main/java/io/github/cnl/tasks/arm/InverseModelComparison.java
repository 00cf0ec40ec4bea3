package io.github.cnl.tasks.arm;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * The learner side by side with what a user would pick instead, on the same data: for each number
 * of joints and each experience, every method is trained on the same postures and asked the same
 * goals ({@link ComparisonExperience}), and its goal errors and times are recorded
 * ({@link ComparisonResult}).
 *
 * <p>The seed of experience {@code e} of the arm with {@code n} joints is
 * {@code SeededRandom.derive(seed, n, e)}; from it the experience draws its postures, goals and
 * learner seed as {@link LearningExperience} does. Results depend on the seed only, not on the
 * number of threads (apart from the time columns).
 */
public final class InverseModelComparison {

    /** The name of the learner without cooperation. */
    public static final String LEARNER_WITHOUT_COOPERATION = "learner-kN0";
    /** The name of the learner with the best neighbourhood multiplier of each arm. */
    public static final String LEARNER_BEST_NEIGHBORHOOD = "learner-kN-best";
    /** The neighbourhood multiplier of an arm missing from the map of best ones. */
    public static final double DEFAULT_BEST_NEIGHBORHOOD = 8;
    /** The file name of the table written by {@link #writeOutputs}. */
    public static final String CSV_FILE = "compare.csv";
    /** The file name of the figure written by {@link #writeOutputs}. */
    public static final String CHART_FILE = "compare.png";

    private final List<Integer> joints;
    private final int episodes;
    private final int trainingSize;
    private final int goalCount;
    private final GoalSampling sampling;
    private final double armLength;
    private final long seed;
    private final int threads;
    private final List<ComparisonMethod> methods;

    private InverseModelComparison(Builder b) {
        this.joints = List.copyOf(b.joints);
        this.episodes = b.episodes;
        this.trainingSize = b.trainingSize;
        this.goalCount = b.goalCount;
        this.sampling = b.sampling;
        this.armLength = b.armLength;
        this.seed = b.seed;
        this.threads = b.threads;
        this.methods = b.methods != null ? b.methods
                : standardMethods(LearnerConfig.DEFAULT_PRECISION_RANGE, Map.of());
    }

    /**
     * @return a builder with the paper's protocol: joints 2, 3, 6, 10, 20, 30, 15 experiences,
     *     1000 training postures, 200 area-uniform goals, arm length 50, seed 0, one thread, and
     *     {@link #standardMethods} at ρ = 0.03 with k_N = 8 for every arm
     */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * The four methods of the study: nearest neighbour, damped least squares, the learner without
     * cooperation and the learner with the best k_N of each arm.
     *
     * @param precisionRange the learners' ρ, in (0, 1]
     * @param bestNeighborhood the best k_N for a number of joints; an arm missing from the map
     *     gets {@value #DEFAULT_BEST_NEIGHBORHOOD}
     * @return the methods, in that order
     * @throws IllegalArgumentException if ρ or a k_N is out of range
     */
    public static List<ComparisonMethod> standardMethods(double precisionRange, Map<Integer, Double> bestNeighborhood) {
        Objects.requireNonNull(bestNeighborhood, "bestNeighborhood");
        Map<Integer, Double> best = new TreeMap<>(bestNeighborhood);
        LearnerInverseModel.Parameters parameters = new LearnerInverseModel.Parameters(precisionRange, 0,
                LearnerConfig.DEFAULT_ERROR_MARGIN, LearnerConfig.DEFAULT_ENDOGENOUS_WEIGHT, 0);
        for (Map.Entry<Integer, Double> e : best.entrySet()) {
            parameters.withNeighborhoodMultiplier(
                    Objects.requireNonNull(e.getValue(), "bestNeighborhood of " + e.getKey() + " joints"));
        }
        return List.of(ComparisonMethod.nearestNeighbor(), ComparisonMethod.dampedLeastSquares(),
                ComparisonMethod.learner(LEARNER_WITHOUT_COOPERATION, parameters, n -> 0),
                ComparisonMethod.learner(LEARNER_BEST_NEIGHBORHOOD, parameters,
                        n -> best.getOrDefault(n, DEFAULT_BEST_NEIGHBORHOOD)));
    }

    /**
     * @param joints an arm's number of joints
     * @param episode an experience's index
     * @return the experience's seed, {@code SeededRandom.derive(seed, joints, episode)}
     */
    public long experienceSeed(int joints, int episode) {
        return SeededRandom.derive(seed, joints, episode);
    }

    /**
     * The shared data of one experience.
     *
     * @param joints an arm's number of joints, one of this comparison's
     * @param episode an experience's index in {@code [0, episodes)}
     * @return its training postures and goals
     * @throws IllegalArgumentException if the arm or the index is not this comparison's
     */
    public ComparisonExperience experience(int joints, int episode) {
        if (!this.joints.contains(joints)) {
            throw new IllegalArgumentException("joints must be one of " + this.joints + ", got " + joints);
        }
        if (episode < 0 || episode >= episodes) {
            throw new IllegalArgumentException("episode must be in [0, " + episodes + "), got " + episode);
        }
        PlanarArm arm = PlanarArm.equalSegments(joints, armLength);
        return ComparisonExperience.create(arm, episode, experienceSeed(joints, episode), trainingSize,
                goalCount, sampling);
    }

    /**
     * Runs every method on every experience.
     *
     * @return one row per method, arm and experience, sorted by method name, then joints, then episode
     */
    public List<ComparisonResult> run() {
        List<int[]> cells = new ArrayList<>();
        for (int n : joints) {
            for (int e = 0; e < episodes; e++) {
                cells.add(new int[] {n, e});
            }
        }
        List<ComparisonResult> results = new ArrayList<>();
        if (threads == 1) {
            for (int[] cell : cells) {
                results.addAll(runExperience(cell[0], cell[1]));
            }
        } else {
            results.addAll(runInParallel(cells));
        }
        results.sort(Comparator.comparing(ComparisonResult::method).thenComparingInt(ComparisonResult::joints)
                .thenComparingInt(ComparisonResult::episode));
        return List.copyOf(results);
    }

    /**
     * Runs the comparison and writes {@value #CSV_FILE} ({@link ComparisonCsv}) and, with
     * {@code plot}, {@value #CHART_FILE} into a directory, creating it if needed.
     *
     * @param directory the output directory
     * @param plot draws the rows into {@value #CHART_FILE}
     * @return the rows written
     * @throws IOException if a file cannot be written
     */
    public List<ComparisonResult> writeOutputs(Path directory, ComparisonPlot plot) throws IOException {
        Objects.requireNonNull(directory, "directory");
        Objects.requireNonNull(plot, "plot");
        List<ComparisonResult> results = run();
        Files.createDirectories(directory);
        ComparisonCsv.write(results, directory.resolve(CSV_FILE));
        plot.write(results, directory.resolve(CHART_FILE));
        return results;
    }

    private List<ComparisonResult> runExperience(int n, int episode) {
        ComparisonExperience experience = experience(n, episode);
        List<ComparisonResult> rows = new ArrayList<>(methods.size());
        for (ComparisonMethod method : methods) {
            rows.add(experience.evaluate(method));
        }
        return rows;
    }

    private List<ComparisonResult> runInParallel(List<int[]> cells) {
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, cells.size()));
        try {
            List<Future<List<ComparisonResult>>> futures = new ArrayList<>();
            for (int[] cell : cells) {
                futures.add(pool.submit(() -> runExperience(cell[0], cell[1])));
            }
            List<ComparisonResult> results = new ArrayList<>();
            for (Future<List<ComparisonResult>> f : futures) {
                results.addAll(f.get());
            }
            return results;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("comparison interrupted", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException r) {
                throw r;
            }
            if (cause instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException("comparison failed: " + cause, cause);
        } finally {
            pool.shutdownNow();
        }
    }

    /** @return the numbers of joints compared, in the given order */
    public List<Integer> joints() {
        return joints;
    }

    /** @return the number of experiences per arm */
    public int episodes() {
        return episodes;
    }

    /** @return the methods compared */
    public List<ComparisonMethod> methods() {
        return methods;
    }

    /**
     * Builds an {@link InverseModelComparison}; each setter checks its argument at once and throws
     * {@link IllegalArgumentException} naming it.
     */
    public static final class Builder {
        private List<Integer> joints = List.of(2, 3, 6, 10, 20, 30);
        private int episodes = 15;
        private int trainingSize = 1000;
        private int goalCount = 200;
        private GoalSampling sampling = GoalSampling.AREA;
        private double armLength = 50;
        private long seed;
        private int threads = 1;
        private List<ComparisonMethod> methods;

        private Builder() {
        }

        /**
         * @param values the numbers of joints, at least one, each &ge; 2, no repeat
         * @return this builder
         */
        public Builder joints(List<Integer> values) {
            Objects.requireNonNull(values, "joints");
            if (values.isEmpty()) {
                throw new IllegalArgumentException("joints must list >= 1 arm, got none");
            }
            Set<Integer> seen = new HashSet<>();
            for (Integer n : values) {
                if (n == null || n < 2) {
                    throw new IllegalArgumentException("joints must be >= 2, got " + n);
                }
                if (!seen.add(n)) {
                    throw new IllegalArgumentException("joints must not repeat, got " + n + " twice");
                }
            }
            this.joints = List.copyOf(values);
            return this;
        }

        /**
         * @param count experiences per arm, &ge; 1
         * @return this builder
         */
        public Builder episodes(int count) {
            if (count < 1) {
                throw new IllegalArgumentException("episodes must be >= 1, got " + count);
            }
            this.episodes = count;
            return this;
        }

        /**
         * @param count training postures per experience, &ge; 1
         * @return this builder
         */
        public Builder trainingSize(int count) {
            if (count < 1) {
                throw new IllegalArgumentException("train must be >= 1, got " + count);
            }
            this.trainingSize = count;
            return this;
        }

        /**
         * @param count goals per experience, &ge; 1
         * @return this builder
         */
        public Builder goals(int count) {
            if (count < 1) {
                throw new IllegalArgumentException("exploit must be >= 1, got " + count);
            }
            this.goalCount = count;
            return this;
        }

        /**
         * @param how how goals are spread over the reachable zone
         * @return this builder
         */
        public Builder goalSampling(GoalSampling how) {
            this.sampling = Objects.requireNonNull(how, "goalSampling");
            return this;
        }

        /**
         * @param length the arms' total length, finite and &gt; 0
         * @return this builder
         */
        public Builder armLength(double length) {
            if (!(length > 0) || !Double.isFinite(length)) {
                throw new IllegalArgumentException("armLength must be finite and > 0, got " + length);
            }
            this.armLength = length;
            return this;
        }

        /**
         * @param base the comparison's base seed
         * @return this builder
         */
        public Builder seed(long base) {
            this.seed = base;
            return this;
        }

        /**
         * @param count worker threads, &ge; 1
         * @return this builder
         */
        public Builder threads(int count) {
            if (count < 1) {
                throw new IllegalArgumentException("threads must be >= 1, got " + count);
            }
            this.threads = count;
            return this;
        }

        /**
         * @param values the methods, at least one, with distinct names
         * @return this builder
         */
        public Builder methods(List<ComparisonMethod> values) {
            Objects.requireNonNull(values, "methods");
            if (values.isEmpty()) {
                throw new IllegalArgumentException("methods must list >= 1 method, got none");
            }
            Set<String> names = new HashSet<>();
            for (ComparisonMethod m : values) {
                Objects.requireNonNull(m, "method");
                if (!names.add(m.name())) {
                    throw new IllegalArgumentException("method names must be distinct, got " + m.name() + " twice");
                }
            }
            this.methods = List.copyOf(values);
            return this;
        }

        /** @return the comparison */
        public InverseModelComparison build() {
            return new InverseModelComparison(this);
        }
    }
}
