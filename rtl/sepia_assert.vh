// The RTL's assertions, on when the build defines SEPIA_ASSERT (every Verilated model,
// rtl/CMakeLists.txt, with verilator --assert) and off, empty, for synthesis. A failing
// one is an SV immediate assertion: Verilator prints "Assertion failed in <instance>.<name>"
// and runs $stop (the C++ drivers then throw); yosys (read_verilog -sv -DSEPIA_ASSERT)
// makes it a $assert cell, for formal checks.
//
//   `SEPIA_ASSERT_AT(name, cond, clk, rst_n)     cond holds at every rising clk edge out of
//                                                reset; name is an identifier
//   `SEPIA_ASSERT_STREAM(name, clk, rst_n, valid, ready, data)
//                                                a valid/ready stream keeps the rules:
//                                                valid, once up, stays up until ready, and
//                                                data (every payload signal, {...}) does not
//                                                change meanwhile (sepia_stream_check.v)
`ifndef SEPIA_ASSERT_VH
`define SEPIA_ASSERT_VH
`ifdef SEPIA_ASSERT
`define SEPIA_ASSERT_AT(name, cond, clk, rst_n) \
  always @(posedge clk) if (rst_n) name: assert (cond);
`define SEPIA_ASSERT_STREAM(name, clk, rst_n, valid, ready, data) \
  sepia_stream_check #(.Width($bits(data))) name ( \
    .clk_i(clk), .rst_ni(rst_n), .valid_i(valid), .ready_i(ready), .data_i(data));
`else
`define SEPIA_ASSERT_AT(name, cond, clk, rst_n)
`define SEPIA_ASSERT_STREAM(name, clk, rst_n, valid, ready, data)
`endif
`endif
