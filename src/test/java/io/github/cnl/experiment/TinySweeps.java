package io.github.cnl.experiment;

import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** Tiny sweeps of the real learner (2 and 3 joints, 50 learning and 20 exploitation cycles) and file helpers. */
public final class TinySweeps {

    static final Study STUDY = ArmStudies.sweep();

    private TinySweeps() {
    }

    /**
     * {@return the sweep's study, its schema and outputs, whose episodes are run by a test's function}
     *
     * @param episodes runs an episode in the test's stead
     */
    static Study sweep(EpisodeFunction episodes) {
        return new Study(ArmStudies.sweepSchema(), episodes, STUDY.outputs());
    }

    /**
     * {@return a value for every metric of the sweep, 0 but the mean error}
     *
     * @param meanError the mean error
     */
    public static Measures measures(double meanError) {
        Measures.Builder b = Measures.builder();
        for (Metric m : ArmStudies.SWEEP_METRICS) {
            b.put(m.name(), m.name().equals("mean_error") ? meanError : 0);
        }
        return b.build();
    }

    /** 2 and 3 joints, k_N 0 and 4, 50 learning and 20 exploitation cycles: 4 cells. */
    static Grid grid() {
        return grid(List.of(2, 3), List.of(0.0, 4.0));
    }

    static Grid grid(List<Integer> joints, List<Double> neighborhoods) {
        return ArmStudies.sweepGrid().values(ArmAxes.JOINTS, joints).values(ArmAxes.NEIGHBORHOOD, neighborhoods)
                .value(ArmAxes.TRAIN, 50).value(ArmAxes.EXPLOIT, 20).build();
    }

    static Plan plan(Grid grid, int episodes, ShardSpec shard) {
        return new Plan(grid, new SeedPlan(42, episodes), shard);
    }

    public static Sweep.Outcome run(Plan plan, Path dir, int threads) throws IOException, InterruptedException {
        return run(STUDY, plan, dir, threads);
    }

    public static Sweep.Outcome run(Study study, Plan plan, Path dir, int threads) throws IOException, InterruptedException {
        try (Sweep sweep = Sweep.prepare(study, plan, dir, false)) {
            return sweep.run(threads, Progress.silent());
        }
    }

    /** The lines of a CSV file without its last {@code drop} columns (the wall times). */
    static List<String> withoutLastColumns(Path file, int drop) {
        try {
            List<String> out = new ArrayList<>();
            for (String line : Files.readAllLines(file)) {
                String[] f = line.split(",", -1);
                out.add(String.join(",", Arrays.copyOf(f, f.length - drop)));
            }
            return out;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The lines of a rows file without the columns of the schema's wall-time metrics. */
    public static List<String> withoutWallTimes(Path file, Schema schema) {
        List<String> header = schema.header();
        List<Boolean> keep = new ArrayList<>();
        for (String column : header) {
            keep.add(schema.metrics().stream().noneMatch(m -> m.wallTime() && m.name().equals(column)));
        }
        try {
            List<String> out = new ArrayList<>();
            for (String line : Files.readAllLines(file)) {
                String[] f = line.split(",", -1);
                List<String> kept = new ArrayList<>();
                for (int i = 0; i < f.length; i++) {
                    if (i >= keep.size() || keep.get(i)) {
                        kept.add(f[i]);
                    }
                }
                out.add(String.join(",", kept));
            }
            return out;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public static List<String> episodes(Path dir) {
        return withoutWallTimes(dir.resolve("episodes.csv"), ArmStudies.sweepSchema());
    }

    /** summary.csv without the four wall-time columns. */
    public static List<String> summary(Path dir) {
        return withoutLastColumns(dir.resolve(SummaryCsv.FILE_NAME), 4);
    }

    /** A hand-made row of the sweep, for tests that need no learner. */
    static Row row(Cell cell, int episode, long seed, double meanError) {
        double none = Double.NaN;
        List<Double> values = new ArrayList<>(List.of(meanError, meanError / 2, 0.005, 0.01, none, none, none, none,
                10.0 + episode, 5.0, 9.0, 1.5, 12.0, 2.0, 3.0, 40.0, 6.0, 0.0, 0.25, 0.01));
        return new Row(cell, episode, seed, values);
    }
}
