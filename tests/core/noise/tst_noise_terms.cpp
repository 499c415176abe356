// The five terms as a type (gyroprint/noise/noise_coefficients.hpp): kAllNoiseTerms is the
// model's order, c[term] is the named field, noise_term(c, j) the same by index, and each
// term's name, IEEE key and conversion belong to that term.
#include <QtTest>

#include <utility>

#include "gyroprint/noise/noise_coefficients.hpp"

using namespace gp;

class TestNoiseTerms : public QObject {
    Q_OBJECT
private slots:
    void indexingReachesTheNamedFields() {
        NoiseCoefficients c;
        const Coefficient* fields[] = {&c.Q, &c.N, &c.B, &c.K, &c.R};
        QCOMPARE(kAllNoiseTerms.size(), std::size_t(kNoiseTerms));
        for (std::size_t i = 0; i < kAllNoiseTerms.size(); ++i) {
            const NoiseTerm t = kAllNoiseTerms[i];
            QCOMPARE(noise_term_index(t), i);
            QCOMPARE(&c[t], fields[i]);
            QCOMPARE(&std::as_const(c)[t], fields[i]);
            QCOMPARE(&noise_term(c, int(i)), fields[i]);
        }
        c[NoiseTerm::K].value = 2.0;
        QCOMPARE(c.K.value, std::optional<double>(2.0));
    }

    void namesKeysAndConversionsFollowTheTerm() {
        const char* names[] = {"Q", "N", "B", "K", "R"};
        const char* keys[] = {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h",
                              "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"};
        const IeeeConversion conv[] = {IeeeUnits::Q_arcsec, IeeeUnits::N_deg_per_sqrt_h,
                                       IeeeUnits::B_deg_per_h, IeeeUnits::K_deg_per_h_per_sqrt_h,
                                       IeeeUnits::R_deg_per_h2};
        for (NoiseTerm t : kAllNoiseTerms) {
            const std::size_t i = noise_term_index(t);
            QCOMPARE(noise_term_name(t), std::string_view(names[i]));
            QCOMPARE(ieee_key(t), std::string_view(keys[i]));
            QCOMPARE(ieee_conversion(t)(1e-3), conv[i](1e-3));
        }
        static_assert(noise_term_name(NoiseTerm::B) == "B");
    }
};

QTEST_GUILESS_MAIN(TestNoiseTerms)
#include "tst_noise_terms.moc"
