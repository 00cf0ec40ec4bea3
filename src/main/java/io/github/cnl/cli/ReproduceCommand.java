package io.github.cnl.cli;

import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.figures.FigureWriter;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.EpisodeParameters;
import io.github.cnl.studies.AnswerMethods;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code cnl reproduce}: the paper's whole grid, then its figures. */
@Command(name = "reproduce", header = "Run the paper's whole grid (resumable), then its figures.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Runs the paper's grid: joints 2,3,6,10,20,30; precision 0.01 and 0.03; neighbourhood "
                + "0,2,...,16; 15 episodes per cell of 1000 learning and 200 exploitation cycles; error "
                + "margin 1, endogenous weight 0.1; goals uniform over the area; seed 0. Resumable like "
                + "'cnl sweep'; then draws the figures into OUT/figures. The same as "
                + "'sweep @experiments/presets/paper.args'; to refresh the committed run, say --out experiments/paper.")
final class ReproduceCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Output directory (default: cnl-reproduce in the working directory).")
    Path out;

    @Option(names = "--shard", paramLabel = "i/N",
            description = "Run only part i of N (figures are then left to 'cnl merge' and 'cnl figures').")
    String shard = "1/1";

    @Mixin
    ExecutionOptions execution;

    private final AnswerMethods methods;
    private final Optional<FigureWriter> figures;

    /**
     * @param methods the exploitations the sweep reads (the paper's runs)
     * @param figures draws the figures, if the figures are available
     */
    public ReproduceCommand(AnswerMethods methods, Optional<FigureWriter> figures) {
        this.methods = Objects.requireNonNull(methods, "methods");
        this.figures = Objects.requireNonNull(figures, "figures");
    }

    /** Runs the grid and draws; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        ShardSpec part;
        try {
            part = Cli.shard(shard);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        Path out = Cli.out(spec, this.out);
        try (AutoCloseable logging = Cli.quietLogging(execution.quiet)) {
            SweepExecution.run(spec, ArmStudies.sweep(methods), ArmStudies.paperPlan(methods, part), out, false, execution);
            if (part.isWhole()) {
                draw(out);
            }
        }
        return 0;
    }

    private void draw(Path out) throws Exception {
        if (figures.isPresent()) {
            Cli.drawFigures(spec, figures.get(), out, out.resolve("figures"));
            List<EpisodeParameters> panels = new ArrayList<>();
            List<String> prefixes = new ArrayList<>();
            for (double kN : new double[] {0, 8}) {
                panels.add(EpisodeParameters.builder().joints(3).precisionRange(0.03)
                        .neighborhoodMultiplier(kN).seed(0).build());
                prefixes.add("fig4-arm-3-joints-kN" + (int) kN);
            }
            Cli.drawArms(spec, panels, out.resolve("figures"), prefixes);
        }
    }
}
