package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One kind of experiment run by the engine: the shape of its rows, the function that runs one
 * episode, and the files written from all rows at the end. A sweep of the arm study and a
 * comparison of inverse models are two studies ({@code ArmStudies}, in {@code io.github.cnl.studies}); both run through
 * {@link Sweep}, resumable, sharded and parallel alike.
 *
 * @param schema the rows' shape
 * @param function runs one episode
 * @param outputs the files written from all rows, beside the rows file
 */
public record Study(Schema schema, EpisodeFunction function, List<ResultWriter> outputs) {

    /**
     * Copies the outputs.
     *
     * @param schema the rows' shape
     * @param function runs one episode
     * @param outputs the files written from all rows, beside the rows file
     * @throws IllegalArgumentException if two files have the same name
     */
    public Study {
        Objects.requireNonNull(schema, "schema");
        Objects.requireNonNull(function, "function");
        outputs = List.copyOf(outputs);
        if (fileNames(schema, outputs).stream().distinct().count() != outputs.size() + 2) {
            throw new IllegalArgumentException("the files of study " + schema.name() + " must have distinct names");
        }
    }

    private static List<String> fileNames(Schema schema, List<ResultWriter> outputs) {
        List<String> names = new ArrayList<>(List.of(schema.rowsFile(), PlanFile.NAME));
        outputs.forEach(o -> names.add(o.fileName()));
        return names;
    }

    /** {@return the names of every file the study writes into its directory: rows, plan, outputs} */
    public List<String> fileNames() {
        return fileNames(schema, outputs);
    }
}
