package io.github.cnl.cli;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.EpisodeFunction;
import io.github.cnl.experiment.OutputDirectory;
import io.github.cnl.experiment.Plan;
import io.github.cnl.experiment.PlannedEpisode;
import io.github.cnl.experiment.ResultTable;
import io.github.cnl.experiment.Row;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.experiment.StudyDirectory;
import io.github.cnl.experiment.SweepRunner;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.ArmTaskKind;
import io.github.cnl.studies.EpisodeBudget;
import io.github.cnl.studies.LearntModel;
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

/** {@code cnl run}: the episodes of one configuration, printed as a table. */
@Command(name = "run", header = "Run the episodes of one configuration and print a table.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Runs --episodes learning episodes of one configuration and prints one line per "
                + "episode and their mean and standard deviation. Errors are in percent of the reachable "
                + "zone's diameter. Seeds are those 'cnl sweep' gives the same cell.")
final class RunCommand implements Callable<Integer>, SweepAxisCommand {

    @Spec
    CommandSpec spec;

    @Option(names = "--episodes", paramLabel = "N", description = "Episodes (default: ${DEFAULT-VALUE}).")
    int episodes = 15;

    @Option(names = "--seed", paramLabel = "SEED", description = "Base seed (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--save-model", paramLabel = "DIR",
            description = "A directory (unlike 'cnl learn --save-model', not a file; created if its parent exists)"
                    + " where each episode's learnt arm model is saved as model-<joints>j-e<episode>.json"
                    + " (model-<joints>j-spatial-e<episode>.json for --task spatial, model-<joints>j-urdf-e<episode>.json"
                    + " for --task urdf; one file: the learner and its"
                    + " arm; with --exploitation jacobian the reacher: its learners, samples, settings and task), for"
                    + " 'cnl predict --model' and, for a reacher, 'cnl reach --model'.")
    Path saveModel;

    @Mixin
    ExecutionOptions execution;

    private final AnswerMethods methods;

    /** @param methods the exploitations {@code --exploitation} reads */
    public RunCommand(AnswerMethods methods) {
        this.methods = Objects.requireNonNull(methods, "methods");
    }

    @Override
    public AnswerMethods methods() {
        return methods;
    }

    @Override
    public boolean single() {
        return true;
    }

    /** Runs the episodes; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        List<PlannedEpisode> planned;
        try {
            planned = new Plan(AxisOptions.read(spec, this).build(), SweepCommand.seeds(episodes, seed),
                    ShardSpec.WHOLE).episodes();
            Cell cell = planned.get(0).cell();
            ArmStudies.sweep(methods).function().check(cell);
            if (saveModel != null) {
                AnswerMethods.exploitationOf(cell).checkSaving(cell);
            }
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        Cli.checkThreads(spec, execution.threads);
        try {
            EpisodeBudget.check(List.of(planned.get(0).cell()), Math.min(execution.threads, planned.size()));
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        EpisodeFunction function = ArmStudies.sweep(methods).function();
        DirectoryLock saving = null;
        if (saveModel != null) {
            try {
                StudyDirectory.refuseStudy(saveModel, "--save-model");
                saving = DirectoryLock.claim(OutputDirectory.prepare(saveModel,
                        planned.stream().map(RunCommand::modelName).toList()));
            } catch (IllegalArgumentException e) {
                throw Cli.usage(spec, "--save-model: " + e.getMessage());
            }
            function = savingModels(planned);
        }
        List<Row> rows = new ArrayList<>();
        try {
            new SweepRunner(function, execution.threads).run(planned, rows::add,
                    Cli.progress(spec, execution.quiet));
        } finally {
            if (saving != null) {
                saving.close();
            }
        }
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

    /**
     * The sweep's episodes that also save each episode's learnt model, named by its episode: each cell's
     * exploitation runs it and gives its model ({@link io.github.cnl.studies.ExploitationMethod#runSaving}).
     */
    private EpisodeFunction savingModels(List<PlannedEpisode> planned) {
        Map<Long, PlannedEpisode> episodeOfSeed = new HashMap<>();
        for (PlannedEpisode e : planned) {
            episodeOfSeed.put(e.seed(), e);
        }
        return (cell, seed) -> AnswerMethods.exploitationOf(cell).runSaving(cell, seed,
                model -> save(episodeOfSeed.get(seed), model));
    }

    /**
     * The model file of an episode: {@code model-<joints>j-e<episode>.json} for the planar arm,
     * {@code model-<joints>j-spatial-e<episode>.json} for the spatial one and
     * {@code model-<joints>j-urdf-e<episode>.json} for a robot's chain, so that the models of two
     * tasks never replace each other.
     */
    static String modelName(PlannedEpisode episode) {
        Cell cell = episode.cell();
        ArmTaskKind kind = cell.get(ArmAxes.TASK);
        String task = kind == ArmTaskKind.PLANAR ? "" : "-" + ArmAxes.TASK.format(kind);
        return "model-" + cell.get(ArmAxes.JOINTS) + "j" + task + "-e" + episode.episode() + ".json";
    }

    private void save(PlannedEpisode episode, LearntModel model) {
        Path file = saveModel.resolve(modelName(episode));
        try {
            model.write(file);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot save " + file + ": " + e.getMessage(), e);
        }
    }
}
