package io.github.cnl.cli;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.OutputDirectory;
import io.github.cnl.experiment.OutputPaths;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.PlanFile;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.StudyDirectory;
import io.github.cnl.figures.ComparisonFigures;
import io.github.cnl.figures.FigureWriter;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code cnl figures}: the paper's figures from a sweep's CSV files, and a comparison's figures
 * ({@link ComparisonFigures}) from its {@code compare.csv}.
 */
@Command(name = "figures", header = "Draw the figures of a sweep's episodes.csv or of a comparison's compare.csv.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Draws the paper's figures from DIR/episodes.csv, and a picture of one learnt arm: the "
                + "first episode of the file (episode 0 of its first cell), replayed from its seed.",
            "Draws a comparison's figures from DIR/compare.csv, as 'cnl compare' does: compare.png, and attempts.png,"
                + " train.png and solved.png when its rows hold several attempt counts, several learning-situation"
                + " counts or a robot's solve rates."})
final class FiguresCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--in", paramLabel = "DIR",
            description = "Directory holding episodes.csv or compare.csv, or both (required).")
    Path in;

    @Option(names = "--out", paramLabel = "DIR", description = "Where to write the figures (default: IN/figures).")
    Path out;

    @Option(names = "--no-arm", description = "Do not replay and draw the first episode's arm.")
    boolean noArm;

    @Option(names = {"-q", "--quiet"}, description = "No INFO log lines (figures skipped for want of cells).")
    boolean quiet;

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
        Optional<Row> first;
        boolean sweep = Files.isRegularFile(in.resolve(EPISODES));
        boolean comparison = Files.isRegularFile(in.resolve(COMPARE));
        try {
            checkInput(in);
            first = noArm || !sweep ? Optional.empty() : firstRow(in.resolve(EPISODES));
            if (out == null) {
                OutputPaths.refuseLink(target, "figures directory");
            } else {
                StudyDirectory.refuseStudy(target, "--out");
            }
            OutputDirectory.prepare(target);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        try (AutoCloseable logging = Cli.quietLogging(quiet)) {
            if (comparison) {
                drawComparison(in.resolve(COMPARE), target);
            }
            if (!sweep) {
                return 0;
            }
            Cli.drawFigures(spec, figures, in, target);
            if (first.isPresent()) {
                Row row = first.get();
                java.nio.file.Path planFile = in.resolve(PlanFile.NAME);
                if (java.nio.file.Files.exists(planFile) && PlanFile.read(planFile,
                        n -> ArmStudies.sweepSchema()).grid().text(ArmAxes.TASK).equals("spatial")) {
                    Plan spatial = PlanFile.read(planFile, n -> ArmStudies.sweepSchema());
                    Cell cell = spatial.episodes().stream()
                            .filter(e -> e.seed() == row.seed()).findFirst().orElseThrow().cell();
                    Cli.drawSpatialArm(spec, cell, row.seed(), target, "arm-" + cell.get(ArmAxes.JOINTS)
                            + "-joints-spatial-e" + row.episode() + ".png");
                    return 0;
                }
                Cli.drawArm(spec, row.cell(), row.seed(), target,
                        "arm-" + row.cell().get(ArmAxes.JOINTS) + "-joints-e" + row.episode());
            }
        }
        return 0;
    }

    private static final String EPISODES = ArmStudies.sweepSchema().rowsFile();
    private static final String COMPARE = ArmStudies.comparisonSchema().rowsFile();

    private void drawComparison(Path compareCsv, Path target) throws IOException {
        List<Path> files;
        try {
            files = ComparisonFigures.writeAll(compareCsv, target);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        PrintWriter out = spec.commandLine().getOut();
        out.println("figures:  " + target + " (" + String.join(", ", files.stream()
                .map(f -> f.getFileName().toString()).toList()) + ")");
        out.flush();
    }

    /** The first episode of an episodes file (episode 0 of its first cell), read without its plan. */
    private static Optional<Row> firstRow(Path file) throws IOException {
        Plan any = new Plan(ArmStudies.sweepGrid().build(), new SeedPlan(0, 1), ShardSpec.WHOLE);
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        if (lines.isEmpty() || !lines.get(0).equals(any.schema().headerLine())) {
            throw new IllegalArgumentException(file + " is not an episodes file: its first line is not the header "
                    + any.schema().headerLine());
        }
        return lines.stream().skip(1).filter(l -> !l.isBlank()).map(l -> {
            try {
                return any.parseRow(l);
            } catch (IllegalArgumentException e) {
                return null;
            }
        }).filter(Objects::nonNull).min(Comparator.comparing(Row::key));
    }

    /**
     * Checks that a directory holds an episodes file or a comparison's rows file.
     *
     * @param dir the directory
     * @throws IllegalArgumentException if it holds neither
     */
    static void checkInput(Path dir) {
        if (!Files.isRegularFile(dir.resolve(EPISODES)) && !Files.isRegularFile(dir.resolve(COMPARE))) {
            throw new IllegalArgumentException("--in " + dir + " holds neither " + EPISODES + " nor " + COMPARE);
        }
    }
}
