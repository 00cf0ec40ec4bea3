package io.github.cnl.experiment.cli;

import io.github.cnl.experiment.EpisodeMerge;
import io.github.cnl.experiment.ResultTable;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code cnl merge}: joins the episodes files of a sweep's shards. */
@Command(name = "merge", header = "Join shards' episodes.csv files into one, with its summary.csv.",
        mixinStandardHelpOptions = true, sortOptions = false,
        description = "Joins the episodes.csv of several shards (or any sweeps) into DIR/episodes.csv and "
                + "writes DIR/summary.csv. Identical rows are kept once (wall times aside); two rows of the "
                + "same experience with different results are refused. An episodes.csv already in DIR is "
                + "merged too.")
public final class MergeCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--out", paramLabel = "DIR", description = "Output directory (required).")
    Path out;

    @Parameters(arity = "1..*", paramLabel = "IN", description = "Episodes files, or directories holding one.")
    List<Path> inputs;

    /** Merges; returns 0 when done. */
    @Override
    public Integer call() throws Exception {
        Cli.requireOut(spec, out);
        EpisodeMerge merge;
        try {
            merge = EpisodeMerge.prepare(out, inputs);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        EpisodeMerge.Outcome outcome = merge.write();
        PrintWriter stdout = spec.commandLine().getOut();
        stdout.print(ResultTable.cells(outcome.summaries()));
        stdout.println("merged " + outcome.rows() + " rows from " + outcome.inputs().size() + " files ("
                + outcome.duplicates() + " duplicates dropped)");
        stdout.println("episodes: " + outcome.episodesFile());
        stdout.println("summary:  " + outcome.summaryFile());
        stdout.flush();
        return 0;
    }
}
