package io.github.cnl.experiment.cli;

import io.github.cnl.tasks.arm.ExperienceRun;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.LearningExperience;
import io.github.cnl.experiment.EpisodeRow;
import io.github.cnl.experiment.ExperienceRunner;
import io.github.cnl.experiment.GridCell;
import io.github.cnl.experiment.OutputDirectory;
import io.github.cnl.experiment.PlannedExperience;
import io.github.cnl.experiment.ResultTable;
import io.github.cnl.experiment.SeedPlan;
import io.github.cnl.experiment.SweepRunner;
import io.github.cnl.persist.ArmModelFile;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code cnl run}: the experiences of one configuration, printed as a table. */
@Command(name = "run", header = "Run the experiences of one configuration and print a table.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Runs --episodes learning experiences of one configuration and prints one line per "
                + "experience and their mean and standard deviation. Errors are in percent of the reachable "
                + "zone's diameter. Seeds are those 'cnl sweep' gives the same cell.")
public final class RunCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--joints", paramLabel = "N", description = "Joints (default: ${DEFAULT-VALUE}).")
    int joints = 3;

    @Option(names = "--arm-length", paramLabel = "L", description = "Total arm length (default: ${DEFAULT-VALUE}).")
    double armLength = 50;

    @Option(names = "--precision", paramLabel = "RHO",
            description = "Precision range ρ, in (0, 1] (default: ${DEFAULT-VALUE}).")
    double precision = 0.03;

    @Option(names = "--neighborhood", paramLabel = "K",
            description = "Neighbourhood multiplier k_N >= 0, 0 = no cooperation (default: ${DEFAULT-VALUE}).")
    double neighborhood = 0;

    @Option(names = "--error-margin", paramLabel = "E", description = "Error margin ε > 0 (default: ${DEFAULT-VALUE}).")
    double errorMargin = 1;

    @Option(names = "--endogenous-weight", paramLabel = "W",
            description = "Weight of endogenous situations, in (0, 1) (default: ${DEFAULT-VALUE}).")
    double endogenousWeight = 0.1;

    @Option(names = "--train", paramLabel = "N", description = "Learning cycles (default: ${DEFAULT-VALUE}).")
    int train = 1000;

    @Option(names = "--exploit", paramLabel = "N", description = "Exploitation cycles (default: ${DEFAULT-VALUE}).")
    int exploit = 200;

    @Option(names = "--goals", paramLabel = "area|radius",
            description = "Goals uniform over the reachable area or in radius (default: area).")
    GoalSampling goals = GoalSampling.AREA;

    @Option(names = "--episodes", paramLabel = "N", description = "Experiences (default: ${DEFAULT-VALUE}).")
    int episodes = 15;

    @Option(names = "--seed", paramLabel = "SEED", description = "Base seed (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--save-model", paramLabel = "DIR",
            description = "Save each experience's learnt arm model into DIR as model-<joints>j-e<episode>.json "
                    + "(with its .arm.json sidecar), for 'cnl predict --model'.")
    Path saveModel;

    @Mixin
    ExecutionOptions execution;

    private final ExperienceRunner runner;

    /** @param runner runs one experience */
    public RunCommand(ExperienceRunner runner) {
        this.runner = Objects.requireNonNull(runner, "runner");
    }

    /** Runs the experiences; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        List<PlannedExperience> planned;
        try {
            GridCell cell = new GridCell(joints, armLength, precision, neighborhood, errorMargin, endogenousWeight,
                    train, exploit, goals);
            if (episodes < 1) {
                throw new IllegalArgumentException("--episodes must be >= 1, got " + episodes);
            }
            planned = new SeedPlan(seed, episodes).experiences(List.of(cell));
            planned.forEach(PlannedExperience::parameters);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        Cli.checkThreads(spec, execution.threads);
        ExperienceRunner effective = runner;
        if (saveModel != null) {
            try {
                OutputDirectory.checkWritable(saveModel);
            } catch (IllegalArgumentException e) {
                throw Cli.usage(spec, "--save-model: " + e.getMessage());
            }
            OutputDirectory.create(saveModel);
            effective = savingModels(planned);
        }
        List<EpisodeRow> rows = new ArrayList<>();
        new SweepRunner(effective, execution.threads).run(planned, rows::add, Cli.progress(spec, execution.quiet));
        rows.sort(Comparator.comparing(EpisodeRow::key));
        PrintWriter out = spec.commandLine().getOut();
        out.println(planned.get(0).cell());
        out.print(ResultTable.episodes(rows));
        if (saveModel != null) {
            out.println("models:   " + saveModel + " (" + planned.size() + " models)");
        }
        out.flush();
        return 0;
    }

    /** A runner that also saves each experience's learner, named by its episode. */
    private ExperienceRunner savingModels(List<PlannedExperience> planned) {
        Map<Long, Integer> episodeOfSeed = new HashMap<>();
        for (PlannedExperience e : planned) {
            episodeOfSeed.put(e.seed(), e.episode());
        }
        return p -> {
            ExperienceRun run = LearningExperience.runDetailed(p);
            Path file = saveModel.resolve("model-" + p.joints() + "j-e" + episodeOfSeed.get(p.seed()) + ".json");
            try {
                ArmModelFile.write(file, run.learner(), p.joints(), p.armLength());
            } catch (IOException e) {
                throw new UncheckedIOException("cannot save " + file + ": " + e.getMessage(), e);
            }
            return run.result();
        };
    }
}
