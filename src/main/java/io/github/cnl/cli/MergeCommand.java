package io.github.cnl.cli;

import io.github.cnl.experiment.CellSummary;
import io.github.cnl.experiment.Merge;
import io.github.cnl.experiment.ResultTable;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmStudies;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code cnl merge}: joins the rows of a plan's shards. */
@Command(name = "merge", header = "Join the shards of a sweep or a comparison into one directory.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Joins the rows of several shards of one plan (their output directories, each with its "
                + "plan.txt) into DIR, with the summary or chart of every row. Inputs of different plans (another "
                + "grid, --seed or study) are refused, and so is a shard whose last row was cut off by a killed run "
                + "(resume it first). Identical rows are kept once (wall times aside); two rows of the same "
                + "episode with different results are refused. What DIR already holds is merged too.")
final class MergeCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Output directory (default: cnl-merge in the working directory).")
    Path out;

    @Parameters(arity = "1..*", paramLabel = "IN", description = "Shards' output directories, or their rows files.")
    List<Path> inputs;

    private final AnswerMethods methods;

    /**
     * A command to be run by picocli.
     *
     * @param methods the methods a comparison's rows may name
     */
    MergeCommand(AnswerMethods methods) {
        this.methods = Objects.requireNonNull(methods, "methods");
    }

    /** Merges; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        Path dir = Cli.out(spec, out);
        Merge merge;
        try {
            merge = Merge.prepare(ArmStudies.byName(methods, CompareCommand.chartWriter()), dir,
                    inputs);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        try (merge) {
            Merge.Outcome outcome = merge.write();
            PrintWriter stdout = spec.commandLine().getOut();
            stdout.print(ResultTable.cells(CellSummary.byCell(outcome.all())));
            stdout.println("merged " + outcome.rows() + " rows from " + outcome.inputs().size() + " files ("
                    + outcome.duplicates() + " duplicates dropped); the plan has " + outcome.planned()
                    + " episodes" + (outcome.rows() < outcome.planned()
                            ? ", " + (outcome.planned() - outcome.rows()) + " still missing" : ", all in"));
            stdout.println(Cli.label(outcome.rowsFile()) + outcome.rowsFile());
            outcome.outputs().forEach(f -> stdout.println(Cli.label(f) + f));
            stdout.flush();
        }
        return 0;
    }
}
