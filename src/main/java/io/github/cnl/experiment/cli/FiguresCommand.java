package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.EpisodesCsv;
import io.github.cnl.experiment.OutputDirectory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code cnl figures}: the paper's figures from a sweep's CSV files. */
@Command(name = "figures", header = "Draw the paper's figures from a sweep's episodes.csv.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Draws the paper's figures from DIR/episodes.csv.")
public final class FiguresCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--in", paramLabel = "DIR", description = "Directory holding episodes.csv (required).")
    Path in;

    @Option(names = "--out", paramLabel = "DIR", description = "Where to write the figures (default: IN/figures).")
    Path out;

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
