package io.github.cnl.cli;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.EpisodeFunction;
import io.github.cnl.experiment.Measures;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ExploitationMethod;
import java.util.Objects;

/**
 * A test's stand-in for the paper's exploitation, under its name: its episodes are a test's function,
 * so that a command's run is tested fast or recorded.
 */
final class PaperStandIn implements ExploitationMethod {

    private final EpisodeFunction episodes;

    private PaperStandIn(EpisodeFunction episodes) {
        this.episodes = Objects.requireNonNull(episodes, "episodes");
    }

    /**
     * {@return the built-in registry but for its paper's exploitation, which runs {@code episodes}}
     *
     * @param episodes runs an episode of the paper's exploitation
     */
    static AnswerMethods registry(EpisodeFunction episodes) {
        AnswerMethods.Builder b = AnswerMethods.builder();
        AnswerMethods.builtIn().methods().forEach(b::register);
        for (ExploitationMethod e : AnswerMethods.builtIn().exploitations()) {
            b.registerExploitation(e == AnswerMethods.PAPER_EXPLOITATION ? new PaperStandIn(episodes) : e);
        }
        return b.build();
    }

    @Override
    public String name() {
        return AnswerMethods.PAPER_EXPLOITATION.name();
    }

    @Override
    public String description() {
        return AnswerMethods.PAPER_EXPLOITATION.description();
    }

    @Override
    public Measures run(Cell cell, long seed) {
        return episodes.run(cell, seed);
    }
}
