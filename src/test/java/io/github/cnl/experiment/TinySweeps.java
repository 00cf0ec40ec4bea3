package io.github.cnl.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** Tiny sweeps of the real learner (2 and 3 joints, 50 learning and 20 exploitation cycles) and file helpers. */
final class TinySweeps {

    private TinySweeps() {
    }

    /** 2 and 3 joints, k_N 0 and 4, 50 learning and 20 exploitation cycles: 4 cells. */
    static ParameterGrid grid() {
        return grid(List.of(2, 3), List.of(0.0, 4.0));
    }

    static ParameterGrid grid(List<Integer> joints, List<Double> neighborhoods) {
        return ParameterGrid.builder().joints(joints).neighborhoods(neighborhoods).trains(List.of(50))
                .exploits(List.of(20)).build();
    }

    static SweepSpec spec(ParameterGrid grid, int episodes, ShardSpec shard) {
        return new SweepSpec(grid, new SeedPlan(42, episodes), shard);
    }

    static Sweep.Outcome run(SweepSpec spec, Path dir, int threads) throws IOException, InterruptedException {
        return Sweep.prepare(spec, dir, false).run(ExperienceRunner.learning(), threads, Progress.silent());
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

    static List<String> episodes(Path dir) {
        return withoutLastColumns(dir.resolve(EpisodesCsv.FILE_NAME), EpisodeRow.TIME_COLUMNS);
    }

    /** summary.csv without the four wall-time columns. */
    static List<String> summary(Path dir) {
        return withoutLastColumns(dir.resolve(SummaryCsv.FILE_NAME), 4);
    }
}
