package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.EpisodeRow;
import io.github.cnl.experiment.EpisodesCsv;
import io.github.cnl.experiment.OutputDirectory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code cnl figures}: the paper's figures from a sweep's CSV files. */
@Command(name = "figures", header = "Draw the paper's figures from a sweep's episodes.csv.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Draws the paper's figures from DIR/episodes.csv, and a picture of one learnt arm: the "
                + "first experience of the file (episode 0 of its first cell), replayed from its seed.")
public final class FiguresCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--in", paramLabel = "DIR", description = "Directory holding episodes.csv (required).")
    Path in;

    @Option(names = "--out", paramLabel = "DIR", description = "Where to write the figures (default: IN/figures).")
    Path out;

    @Option(names = "--no-arm", description = "Do not replay and draw the first experience's arm.")
    boolean noArm;

    private final FigureWriter figures;

    /** @param figures draws the figures */
    public FiguresCommand(FigureWriter figures) {
        this.figures = Objects.requireNonNull(figures, "figures");
    }

    /** Draws; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        if (in == null) {
            throw Cli.usage(spec, "missing required option --in=DIR");
        }
        Path target = out == null ? in.resolve("figures") : out;
        try {
            checkInput(in);
            OutputDirectory.checkWritable(target);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        Cli.drawFigures(spec, figures, in, target);
        if (!noArm) {
            List<EpisodeRow> rows = new ArrayList<>(EpisodesCsv.read(in.resolve(EpisodesCsv.FILE_NAME)).rows());
            if (!rows.isEmpty()) {
                rows.sort(Comparator.comparing(EpisodeRow::key));
                EpisodeRow first = rows.get(0);
                Cli.drawArm(spec, first.cell().parameters(first.seed()), target,
                        "arm-" + first.cell().joints() + "-joints-e" + first.episode());
            }
        }
        return 0;
    }

    /**
     * Checks that a directory holds an episodes file.
     *
     * @param dir the directory
     * @throws IllegalArgumentException if it does not
     */
    static void checkInput(Path dir) {
        if (!Files.isRegularFile(dir.resolve(EpisodesCsv.FILE_NAME))) {
            throw new IllegalArgumentException("--in " + dir + " holds no " + EpisodesCsv.FILE_NAME);
        }
    }
}
