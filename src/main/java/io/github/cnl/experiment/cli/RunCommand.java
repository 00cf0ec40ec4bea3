package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.ArmAxes;
import io.github.cnl.experiment.ArmStudies;
import io.github.cnl.experiment.ArmTaskKind;
import io.github.cnl.experiment.ExperienceRunner;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.OutputDirectory;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.PlannedExperience;
import io.github.cnl.experiment.ResultTable;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.Schema;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.SweepRunner;
import io.github.cnl.persist.ArmModel;
import io.github.cnl.persist.ArmModelFile;
import io.github.cnl.tasks.arm.ExperienceRun;
import io.github.cnl.tasks.arm.LearningExperience;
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
public final class RunCommand implements Callable<Integer>, AxisOptions.Command {

    @Spec
    CommandSpec spec;

    @Option(names = "--episodes", paramLabel = "N", description = "Experiences (default: ${DEFAULT-VALUE}).")
    int episodes = 15;

    @Option(names = "--seed", paramLabel = "SEED", description = "Base seed (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--save-model", paramLabel = "DIR",
            description = "Save each experience's learnt arm model into DIR as model-<joints>j-e<episode>.json "
                    + "(one file: the learner and its arm), for 'cnl predict --model'.")
    Path saveModel;

    @Mixin
    ExecutionOptions execution;

    private final ExperienceRunner runner;

    /** @param runner runs one experience */
    public RunCommand(ExperienceRunner runner) {
        this.runner = Objects.requireNonNull(runner, "runner");
    }

    @Override
    public Schema schema() {
        return ArmStudies.sweepSchema();
    }

    @Override
    public Grid.Builder defaults() {
        return ArmStudies.sweepGrid();
    }

    @Override
    public boolean single() {
        return true;
    }

    /** Runs the experiences; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        List<PlannedExperience> planned;
        try {
            planned = new Plan(AxisOptions.read(spec, this).build(), SweepCommand.seeds(episodes, seed),
                    ShardSpec.WHOLE).experiences();
            ArmStudies.experience(planned.get(0).cell(), 0);
            if (saveModel != null && planned.get(0).cell().get(ArmAxes.TASK) != ArmTaskKind.PLANAR) {
                throw new IllegalArgumentException("--save-model saves planar arm models only, not --task spatial");
            }
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        Cli.checkThreads(spec, execution.threads);
        ExperienceRunner effective = runner;
        if (saveModel != null) {
            try {
                OutputDirectory.prepare(saveModel);
            } catch (IllegalArgumentException e) {
                throw Cli.usage(spec, "--save-model: " + e.getMessage());
            }
            effective = savingModels(planned);
        }
        List<Row> rows = new ArrayList<>();
        new SweepRunner(ArmStudies.sweep(effective).function(), execution.threads).run(planned, rows::add,
                Cli.progress(spec, execution.quiet));
        rows.sort(Comparator.comparing(Row::key));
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
                ArmModelFile.write(file, new ArmModel(run.learner(), p.task()));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot save " + file + ": " + e.getMessage(), e);
            }
            return run.result();
        };
    }
}
